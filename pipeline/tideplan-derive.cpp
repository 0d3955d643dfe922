// Stage: value.nc + flow.nc -> maps.nc. Deployment maps and the best deployment, isochrones,
// rendezvous maps and the optimal trajectories, as the scenario asks for them
// (planners/derive_products.hpp makes them).
#include "core/errors.hpp"
#include "io/artefacts/artefact_names.hpp"
#include "io/artefacts/flow_artefact.hpp"
#include "io/artefacts/maps_artefact.hpp"
#include "io/log.hpp"
#include "io/scenario/derive_request.hpp"
#include "pipeline/stage/stage_main.hpp"
#include "planners/derive_products.hpp"
#include "planners/mission_products.hpp"

using namespace tideplan;
namespace names = tideplan::artefacts;

namespace {

void run(const StageContext& ctx) {
  const Scenario& s = ctx.scenario;
  const ValueArtefact values = read_values(s.artefact(names::kValue));
  const FlowField flow = read_flow(s.artefact(names::kFlow));
  if (!flow.grid.same_as(values.by_speed.front().grid))
    throw InputError(s.artefact(names::kValue).string() + ": grid differs from " + s.artefact(names::kFlow).string() +
                     " (expected value.nc solved from this flow.nc; rerun tideplan-solve)");
  DeriveRequest request = derive_request(s, values);
  request.mission = mission_request(s, values, flow);

  std::vector<DeriveNote> notes;
  DerivedProducts out = derive_products(request, values.by_speed, flow, values.target, notes);
  if (request.mission)
    derive_mission_products(request, values.mission_stages, values.greedy_legs, CurrentSampler(flow), out, notes);
  for (const DeriveNote& n : notes) n.warning ? Log::warn(n.text) : Log::info(n.text);
  out.crs_wkt = values.crs_wkt;
  write_maps(s.artefact(names::kMaps), out, {"tideplan-derive", s.name, ""});
  Log::info("wrote " + s.artefact(names::kMaps).string());
}

StageFiles files(const Scenario& s) {
  StageFiles io{{s.artefact(names::kValue), s.artefact(names::kFlow)}, {s.artefact(names::kMaps)}};
  if (!s.deployment.candidate_area.empty()) io.inputs.push_back(s.deployment.candidate_area);
  return io;
}

}  // namespace

int main(int argc, char** argv) {
  return run_stage(argc, argv, {"tideplan-derive",
                                "Deployment maps, isochrones, rendezvous maps and trajectories from value.nc (maps.nc)",
                                nullptr, run, files});
}
