#pragma once
// The synthetic forecast as a whole: a grid, its estuary cells, a tide and the continuity
// currents, stepped through time. The caller writes each step out (io/delft3d_map_writer).
#include "synthetic/continuity_currents.hpp"
#include "synthetic/harmonic_tide.hpp"

namespace tideplan {

struct SyntheticForecastStep {
  UtcSeconds time = 0;
  double level_m = 0;
  StaggeredFlow flow;
};

class SyntheticForecast {
 public:
  SyntheticForecast(const CurvilinearGrid& grid, const EstuaryCells& cells, HarmonicTide tide,
                    const ContinuitySettings& settings);
  void step(UtcSeconds t, SyntheticForecastStep& out);
  const HarmonicTide& tide() const { return tide_; }
  int factorisations() const { return currents_.factorisations(); }

 private:
  HarmonicTide tide_;
  ContinuityCurrents currents_;
};

}  // namespace tideplan
