// Stage: model output (forecast.path, forecast.layout) -> forecast.nc. CF quantities on the
// model's own grid, over the span the scenario's window needs.
#include <filesystem>

#include "io/artefacts/artefact_names.hpp"
#include "io/readers/forecast_files.hpp"
#include "io/stages/ingest_stage.hpp"
#include "io/stages/travel_depth_stages.hpp"
#include "io/log.hpp"
#include "pipeline/stage/stage_main.hpp"

using namespace tideplan;
namespace names = tideplan::artefacts;

namespace {

void run(const StageContext& ctx) {
  const Scenario& s = ctx.scenario;
  const ForecastArtefact a = ingest_forecast(s);
  // Travel depths: the current at each depth as a forecast of its own (the readers interpolate
  // between the model's layers, io/readers/model_file.hpp). Written before forecast.nc, so that
  // an up-to-date forecast.nc means every depth's is too.
  for (std::size_t k = 0; s.vehicle.depth && k < s.vehicle.depth->travel.count(); ++k) {
    const Scenario at = scenario_at_travel_depth(s, k);
    const auto path = travel_depth_artefact(s, k, names::kForecast);
    std::filesystem::create_directories(path.parent_path());
    write_forecast(path, ingest_forecast(at), {"tideplan-ingest", s.name, "current at " + at.forecast.current_layer});
    Log::info("wrote " + path.string());
  }
  write_forecast(s.artefact(names::kForecast), a, {"tideplan-ingest", s.name, ""});
  Log::info("wrote " + s.artefact(names::kForecast).string());
}

StageFiles files(const Scenario& s) {
  // A glob that matches nothing is an error here already (exit 2): an input that is not
  // there must never let yesterday's forecast.nc pass for up to date.
  StageFiles io{expand_forecast_path(s.forecast.path), {s.artefact(names::kForecast)}};
  for (std::size_t k = 0; s.vehicle.depth && k < s.vehicle.depth->travel.count(); ++k)
    io.outputs.push_back(travel_depth_artefact(s, k, names::kForecast));
  return io;
}

}  // namespace

int main(int argc, char** argv) {
  return run_stage(argc, argv, {"tideplan-ingest", "Model forecast (Delft3D-FLOW, ROMS or CF NetCDF) -> forecast.nc",
                                nullptr, run, files});
}
