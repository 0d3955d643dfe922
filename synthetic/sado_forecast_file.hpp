#pragma once
// What tideplan-synth-forecast does: the part of the synthetic Sado forecast a scenario asks
// for (forecast.synthetic: start, duration, step, resolution; docs/synthetic-forecast.md),
// written as a Delft3D-FLOW map file. Spans outside the 12-day product and model grids too
// big for memory are refused (InputError naming the key) before anything is built.
#include <filesystem>

#include "io/scenario/scenario.hpp"

namespace tideplan {

std::filesystem::path synthetic_forecast_path(const Scenario& s);  // <work_dir>/synthetic/sado-map.nc
// Nothing (a log line) unless forecast.synthetic.enabled.
void write_synthetic_sado_forecast(const Scenario& s);

}  // namespace tideplan
