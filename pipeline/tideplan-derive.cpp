// Stage: value.nc + flow.nc -> maps.nc. Deployment maps and the best deployment, isochrones,
// rendezvous maps and the optimal trajectories, as the scenario asks for them
// (planners/derive_products.hpp makes them).
#include <cmath>
#include <cstdio>
#include <optional>

#include "core/errors.hpp"
#include "io/artefacts/artefact_names.hpp"
#include "io/artefacts/ensemble_artefact.hpp"
#include "io/artefacts/flow_artefact.hpp"
#include "io/artefacts/maps_artefact.hpp"
#include "io/log.hpp"
#include "io/scenario/derive_request.hpp"
#include "pipeline/stage/stage_main.hpp"
#include "io/stages/ensemble_members.hpp"
#include "io/stages/travel_depth_stages.hpp"
#include "planners/derive_products.hpp"
#include "planners/ensemble_products.hpp"
#include "planners/depth_products.hpp"
#include "planners/energy_products.hpp"
#include "planners/mission_products.hpp"

using namespace tideplan;
namespace names = tideplan::artefacts;

namespace {

// The members tideplan-ensemble wrote, checked against the central run: same grid, speeds and
// departures, or the member is stale (InputError naming it).
struct MemberFiles {
  std::vector<ValueArtefact> values;
  std::vector<FlowField> flows;
};
MemberFiles read_members(const Scenario& s, const ValueArtefact& central) {
  // Every member's currents, obstacles, clearance and value functions are held at once
  // (docs/ensembles.md): refused before reading when they do not fit.
  const FlowHeader flow = read_flow_header(s.artefact(names::kFlow));
  const double cells = double(flow.grid.size());
  const double per_member = cells * double(flow.times) * (3 * sizeof(float) + 1) +
                            cells * double(central.by_speed.front().kept_layers()) * sizeof(float) *
                                double(central.by_speed.size());
  s.check_memory(per_member * double(s.ensemble.count()),
                 "holding the " + std::to_string(s.ensemble.count()) + " members' flow.nc and value.nc at once",
                 "use fewer ensemble.members or a coarser area.resolution_m");
  MemberFiles m;
  for (int member = 1; member <= static_cast<int>(s.ensemble.count()); ++member) {
    const auto folder = member_folder(s, member);
    m.values.push_back(read_values(folder / names::kValue));
    m.flows.push_back(read_flow(folder / names::kFlow));
    const ValueArtefact& v = m.values.back();
    for (const ValueFunction& c : central.by_speed) {
      const ValueFunction* mine = v.for_speed(c.speed_mps);
      if (!mine || !mine->grid.same_as(c.grid) || mine->departures != c.departures)
        throw InputError((folder / names::kValue).string() + ": expected the central run's grid, speeds and departures "
                         "(a member of another run; rerun tideplan-ensemble)");
    }
  }
  return m;
}

// The main vehicle's value function at travel depth k (`file` of the depth's folder), checked
// against value.nc: same grid and departures, or it is stale (InputError naming it).
ValueFunction depth_value(const Scenario& s, std::size_t k, const char* file, const ValueArtefact& central) {
  const auto path = travel_depth_artefact(s, k, file);
  ValueArtefact a = read_values(path);
  const ValueFunction& c = *central.for_speed(s.vehicle.speed_mps);
  // The depth files hold the main vehicle's speed alone.
  if (a.by_speed.size() != 1 || !same_speed(a.by_speed.front().speed_mps, c.speed_mps) ||
      !a.by_speed.front().grid.same_as(c.grid) || a.by_speed.front().departures != c.departures)
    throw InputError(path.string() + ": expected value.nc's grid, vehicle speed and departures (rerun tideplan-solve)");
  return std::move(a.by_speed.front());
}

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
  if (request.energy)
    derive_energy_products(request, *values.energy, values.pareto, CurrentSampler(flow),
                           values.for_speed(values.energy->cost.top_speed()), out, notes);
  if (s.vehicle.depth) {
    std::vector<ValueFunction> chosen, held;
    std::vector<FlowField> flows;
    for (std::size_t k = 0; k < s.vehicle.depth->travel.count(); ++k) {
      chosen.push_back(depth_value(s, k, names::kValue, values));
      held.push_back(depth_value(s, k, kFixedDepthValue, values));
      flows.push_back(read_flow(travel_depth_artefact(s, k, names::kFlow)));
    }
    std::vector<const FlowField*> flow_of;
    for (const FlowField& f : flows) flow_of.push_back(&f);
    derive_depth_products(request, s.vehicle.depth->travel, chosen, held, flow_of, out, notes);
  }
  std::optional<EnsembleValueStatistics> ensemble;
  if (s.ensemble.enabled()) {
    const MemberFiles m = read_members(s, values);
    std::vector<EnsembleMember> members;
    for (std::size_t k = 0; k < m.values.size(); ++k) members.push_back({&m.values[k].by_speed, &m.flows[k]});
    ensemble = derive_ensemble_products(request, *values.for_speed(request.speed_mps), values.target, members,
                                        s.deployment.robust, s.ensemble.deadline, out);
    char buf[200];
    if (out.ensemble->plan) {
      int arrived = 0;
      for (double t : out.ensemble->plan->own_feedback_s) arrived += std::isfinite(t);
      std::snprintf(buf, sizeof buf, "ensemble: %zu members; the best deployment arrives in %d of them", members.size(), arrived);
    } else {
      std::snprintf(buf, sizeof buf, "ensemble: %zu members; no best deployment to fly in them", members.size());
    }
    notes.push_back({false, buf});
  }
  for (const DeriveNote& n : notes) n.warning ? Log::warn(n.text) : Log::info(n.text);
  out.crs_wkt = values.crs_wkt;
  // ensemble.nc first: maps.nc, the stage's last output, says the set is complete.
  if (ensemble) write_ensemble(s.artefact(names::kEnsemble), *ensemble, values.crs_wkt, {"tideplan-derive", s.name, ""});
  write_maps(s.artefact(names::kMaps), out, {"tideplan-derive", s.name, ""});
  Log::info("wrote " + s.artefact(names::kMaps).string());
}

StageFiles files(const Scenario& s) {
  StageFiles io{{s.artefact(names::kValue), s.artefact(names::kFlow)}, {s.artefact(names::kMaps)}};
  if (!s.deployment.candidate_area.empty()) io.inputs.push_back(s.deployment.candidate_area);
  for (std::size_t k = 0; s.vehicle.depth && k < s.vehicle.depth->travel.count(); ++k)
    for (const char* f : {names::kValue, kFixedDepthValue, names::kFlow}) io.inputs.push_back(travel_depth_artefact(s, k, f));
  if (s.ensemble.enabled()) {
    for (int member = 1; member <= static_cast<int>(s.ensemble.count()); ++member)
      for (const char* f : {names::kValue, names::kFlow}) io.inputs.push_back(member_folder(s, member) / f);
    io.outputs.insert(io.outputs.begin(), s.artefact(names::kEnsemble));
  }
  return io;
}

}  // namespace

int main(int argc, char** argv) {
  return run_stage(argc, argv, {"tideplan-derive",
                                "Deployment maps, isochrones, rendezvous maps and trajectories from value.nc (maps.nc)",
                                nullptr, run, files});
}
