#pragma once
// A water level from a few harmonic constituents (M2, S2, M4), uniform in space, phased so
// that a chosen low water falls at a chosen instant.
#include <vector>

#include "core/clock.hpp"

namespace tideplan {

struct TidalConstituent {
  double amplitude_m = 0;
  double period_s = 0;
  double phase_rad = 0;  // the constituent is amplitude * cos(2 pi (t - t_ref) / period - phase)
};

class HarmonicTide {
 public:
  // Constituents relative to t_ref; `anchor_low_water` names the instant at which the low
  // water nearest to it must fall: the whole signal is shifted in time to put it there.
  HarmonicTide(std::vector<TidalConstituent> constituents, UtcSeconds t_ref, UtcSeconds anchor_low_water);

  double level_m(UtcSeconds t) const;
  double rate_mps(UtcSeconds t) const;  // d(level)/dt
  // The low water nearest to `near` (within half an M2 period), found by golden-section search.
  UtcSeconds low_water_near(UtcSeconds near) const;
  double shift_s() const { return shift_s_; }
  // Largest possible |d(level)/dt|: all constituents in phase.
  double peak_rate_mps() const;

 private:
  double unshifted(double t) const;
  std::vector<TidalConstituent> constituents_;
  UtcSeconds t_ref_;
  double shift_s_ = 0;
};

// The synthetic Sado tide: M2 1.12 m, S2 0.40 m (spring range about 3 m, Setubal's unit of
// height 1.61 m), M4 0.08 m with flood dominance; springs about 1.5 days after the new moon
// of 2018-09-09 18:01 UTC; a low water at 2018-09-13T23:27Z as in the reference study.
HarmonicTide sado_tide();

}  // namespace tideplan
