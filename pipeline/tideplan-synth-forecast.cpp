// Stage: the synthetic Sado forecast (docs/synthetic-forecast.md) -> a Delft3D-FLOW map file
// in <work_dir>/synthetic/, for scenarios with forecast.synthetic.enabled
// (synthetic/sado_forecast_file.hpp makes it).
#include "pipeline/stage/stage_main.hpp"
#include "synthetic/sado_forecast_file.hpp"

using namespace tideplan;

namespace {

void run(const StageContext& ctx) { write_synthetic_sado_forecast(ctx.scenario); }

StageFiles files(const Scenario& s) {
  if (!s.forecast.synthetic.enabled) return {};
  return {{s.forecast.synthetic.land_mask}, {synthetic_forecast_path(s)}};
}

}  // namespace

int main(int argc, char** argv) {
  return run_stage(argc, argv,
                   {"tideplan-synth-forecast", "Synthetic Delft3D-FLOW forecast of the Sado estuary (currents are synthetic)",
                    nullptr, run, files});
}
