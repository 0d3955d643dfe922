#include "synthetic/synthetic_forecast.hpp"

namespace tideplan {

SyntheticForecast::SyntheticForecast(const CurvilinearGrid& grid, const EstuaryCells& cells, HarmonicTide tide,
                                     const ContinuitySettings& settings)
    : tide_(std::move(tide)), currents_(grid, cells, settings) {}

void SyntheticForecast::step(UtcSeconds t, SyntheticForecastStep& out) {
  out.time = t;
  out.level_m = tide_.level_m(t);
  const double rate = tide_.rate_mps(t);
  // The along-shore current follows the rise and fall of the tide outside (flood one way, ebb
  // the other), at full strength at spring flood.
  currents_.step(out.level_m, rate, rate / tide_.peak_rate_mps(), out.flow);
}

}  // namespace tideplan
