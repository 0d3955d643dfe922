// Stage: forecast.nc -> flow.nc. The forecast on the solver's Cartesian space-time grid over
// the operational area, with land, dry and shallow cells and exclusion zones as obstacles.
#include "core/errors.hpp"
#include "io/artefacts/flow_artefact.hpp"
#include "io/stages/regrid_stage.hpp"
#include "io/log.hpp"
#include "io/scenario/place.hpp"
#include "io/scenario/scenario_window.hpp"
#include "pipeline/stage/stage_main.hpp"

using namespace tideplan;

namespace {

// Checked here too, so that a target on land is refused before flow.nc is written.
void check_target(const Scenario& s, const FlowField& flow) {
  const PlanePoint c = place_to_plane(s.target.centre, flow.crs_wkt);
  const PlaneGrid& g = flow.grid;
  if (!g.contains(c.x_m, c.y_m))
    throw InputError(s.file.string() + ": key 'target': the centre lies outside the operational area (area.*)");
  const std::size_t node = g.index(static_cast<int>(std::lround(g.fi(c.x_m))), static_cast<int>(std::lround(g.fj(c.y_m))));
  for (std::size_t k = 0; k < flow.times.size(); ++k)
    if (flow.obstacle[k * g.size() + node])
      throw InputError(s.file.string() + ": key 'target': the centre lies on land or an obstacle at " +
                       format_iso8601(flow.times[k]) + " (expected a target in water)");
}

void run(const StageContext& ctx) {
  const Scenario& s = ctx.scenario;
  const auto forecast_path = s.artefact("forecast.nc");
  const ForecastArtefact a = read_forecast(forecast_path);
  resolve_window(s, a.forecast.times, a.window_start, forecast_path.string());
  const FlowField flow = regrid_forecast(s, a.forecast);
  check_target(s, flow);
  write_flow(s.artefact("flow.nc"), flow, {"tideplan-regrid", s.name, ""}, a.window_start);
  Log::info("wrote " + s.artefact("flow.nc").string());
}

StageFiles files(const Scenario& s) {
  StageFiles io{{s.artefact("forecast.nc")}, {s.artefact("flow.nc")}};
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
