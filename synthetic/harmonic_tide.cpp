#include "synthetic/harmonic_tide.hpp"

#include <cmath>
#include <numbers>

namespace tideplan {

namespace {
constexpr double kTwoPi = 2 * std::numbers::pi;
constexpr double kM2PeriodS = 12.4206012 * 3600;
}  // namespace

HarmonicTide::HarmonicTide(std::vector<TidalConstituent> constituents, UtcSeconds t_ref,
                           UtcSeconds anchor_low_water)
    : constituents_(std::move(constituents)), t_ref_(t_ref) {
  shift_s_ = anchor_low_water - low_water_near(anchor_low_water);
}

double HarmonicTide::unshifted(double t) const {
  double z = 0;
  for (const auto& c : constituents_) z += c.amplitude_m * std::cos(kTwoPi * (t - t_ref_) / c.period_s - c.phase_rad);
  return z;
}

double HarmonicTide::level_m(UtcSeconds t) const { return unshifted(t - shift_s_); }

double HarmonicTide::rate_mps(UtcSeconds t) const {
  double r = 0;
  for (const auto& c : constituents_) {
    const double w = kTwoPi / c.period_s;
    r -= c.amplitude_m * w * std::sin(w * (t - shift_s_ - t_ref_) - c.phase_rad);
  }
  return r;
}

double HarmonicTide::peak_rate_mps() const {
  double r = 0;
  for (const auto& c : constituents_) r += c.amplitude_m * kTwoPi / c.period_s;
  return r;
}

UtcSeconds HarmonicTide::low_water_near(UtcSeconds near) const {
  // Coarse scan for the lowest sample, then golden section on the bracket around it.
  const double half = 0.5 * kM2PeriodS, step = 300;
  double best = near, best_z = level_m(near);
  for (double t = near - half; t <= near + half; t += step)
    if (const double z = level_m(t); z < best_z) best = t, best_z = z;
  double a = best - step, b = best + step;
  const double g = (std::sqrt(5.0) - 1) / 2;
  double c = b - g * (b - a), d = a + g * (b - a);
  while (b - a > 0.01) {
    if (level_m(c) < level_m(d)) b = d;
    else a = c;
    c = b - g * (b - a);
    d = a + g * (b - a);
  }
  return 0.5 * (a + b);
}

HarmonicTide sado_tide() {
  const UtcSeconds springs = *parse_iso8601("2018-09-11T06:00Z");
  // M2 and S2 both at high water at `springs`; M4's phase makes the rise shorter than the
  // fall (flood dominance, as in shallow meso-tidal estuaries).
  std::vector<TidalConstituent> c{{1.12, kM2PeriodS, 0.0},
                                  {0.40, 12.0 * 3600, 0.0},
                                  {0.08, 0.5 * kM2PeriodS, -0.5 * std::numbers::pi}};
  return HarmonicTide(std::move(c), springs, *parse_iso8601("2018-09-13T23:27Z"));
}

}  // namespace tideplan
