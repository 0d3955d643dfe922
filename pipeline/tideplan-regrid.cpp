// Stage: forecast.nc -> flow.nc. The forecast on the solver's Cartesian space-time grid over
// the operational area, with land, dry and shallow cells and exclusion zones as obstacles.
#include "io/artefacts/artefact_names.hpp"
#include "io/artefacts/flow_artefact.hpp"
#include "io/stages/regrid_stage.hpp"
#include "io/stages/target_in_water.hpp"
#include "io/stages/travel_depth_stages.hpp"
#include "core/errors.hpp"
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
  // Travel depths: each depth's current with its own obstacles (water too shallow for it). The
  // target is reached at any depth, so only the scenario's own flow must hold it in water.
  for (std::size_t k = 0; s.vehicle.depth && k < s.vehicle.depth->travel.count(); ++k) {
    const Scenario at = scenario_at_travel_depth(s, k);
    const ForecastArtefact d = read_forecast(travel_depth_artefact(s, k, names::kForecast));
    if (d.forecast.times != a.forecast.times)
      throw InputError(travel_depth_artefact(s, k, names::kForecast).string() +
                       ": not the times of forecast.nc (run tideplan-ingest again)");
    const auto path = travel_depth_artefact(s, k, names::kFlow);
    write_flow(path, regrid_forecast(at, d.forecast), {"tideplan-regrid", s.name, "current at " + at.forecast.current_layer},
               a.window_start);
    Log::info("wrote " + path.string());
  }
  write_flow(s.artefact(names::kFlow), flow, {"tideplan-regrid", s.name, ""}, a.window_start);
  Log::info("wrote " + s.artefact(names::kFlow).string());
}

StageFiles files(const Scenario& s) {
  StageFiles io{{s.artefact(names::kForecast)}, {s.artefact(names::kFlow)}};
  for (std::size_t k = 0; s.vehicle.depth && k < s.vehicle.depth->travel.count(); ++k) {
    io.inputs.push_back(travel_depth_artefact(s, k, names::kForecast));
    io.outputs.push_back(travel_depth_artefact(s, k, names::kFlow));
  }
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
