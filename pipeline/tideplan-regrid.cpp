// Stage: forecast.nc -> flow.nc. The forecast on the solver's Cartesian space-time grid over
// the operational area, with land, dry and shallow cells and exclusion zones as obstacles.
#include "io/artefacts/artefact_names.hpp"
#include "io/artefacts/flow_artefact.hpp"
#include "io/stages/regrid_stage.hpp"
#include "io/stages/target_in_water.hpp"
#include "io/log.hpp"
#include "io/scenario/scenario_window.hpp"
#include "pipeline/stage/stage_main.hpp"

using namespace tideplan;
namespace names = tideplan::artefacts;

namespace {

void run(const StageContext& ctx) {
  const Scenario& s = ctx.scenario;
  const auto forecast_path = s.artefact(names::kForecast);
  const ForecastArtefact a = read_forecast(forecast_path);
  resolve_window(s, a.forecast.times, a.window_start, forecast_path.string());
  const FlowField flow = regrid_forecast(s, a.forecast);
  target_in_water(s, flow);  // before flow.nc is written
  write_flow(s.artefact(names::kFlow), flow, {"tideplan-regrid", s.name, ""}, a.window_start);
  Log::info("wrote " + s.artefact(names::kFlow).string());
}

StageFiles files(const Scenario& s) {
  StageFiles io{{s.artefact(names::kForecast)}, {s.artefact(names::kFlow)}};
  if (!s.area.polygon.empty()) io.inputs.push_back(s.area.polygon);
  if (!s.obstacles.land_polygons.empty()) io.inputs.push_back(s.obstacles.land_polygons);
  for (const auto& z : s.obstacles.exclusion_zones) io.inputs.push_back(z);
  return io;
}

}  // namespace

int main(int argc, char** argv) {
  return run_stage(argc, argv, {"tideplan-regrid", "forecast.nc -> flow.nc on the scenario's Cartesian grid",
                                nullptr, run, files});
}
