// Stage: model output (forecast.path, forecast.layout) -> forecast.nc. CF quantities on the
// model's own grid, over the span the scenario's window needs.
#include "io/artefacts/artefact_names.hpp"
#include "io/readers/forecast_files.hpp"
#include "io/stages/ingest_stage.hpp"
#include "io/log.hpp"
#include "pipeline/stage/stage_main.hpp"

using namespace tideplan;
namespace names = tideplan::artefacts;

namespace {

void run(const StageContext& ctx) {
  const Scenario& s = ctx.scenario;
  const ForecastArtefact a = ingest_forecast(s);
  write_forecast(s.artefact(names::kForecast), a, {"tideplan-ingest", s.name, ""});
  Log::info("wrote " + s.artefact(names::kForecast).string());
}

StageFiles files(const Scenario& s) {
  // A glob that matches nothing is an error here already (exit 2): an input that is not
  // there must never let yesterday's forecast.nc pass for up to date.
  return {expand_forecast_path(s.forecast.path), {s.artefact(names::kForecast)}};
}

}  // namespace

int main(int argc, char** argv) {
  return run_stage(argc, argv, {"tideplan-ingest", "Model forecast (Delft3D-FLOW, ROMS or CF NetCDF) -> forecast.nc",
                                nullptr, run, files});
}
