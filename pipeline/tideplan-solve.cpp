// Stage: flow.nc -> value.nc. The value function of each distinct vehicle speed; with energy
// plans (vehicle.cost.energy) the main vehicle's least energy too; with travel depths, the
// main vehicle's at each depth, choosing the depth and holding it.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>

#include "core/solver/depth_solver.hpp"
#include "core/solver/mission_solver.hpp"
#include "core/solver/value_solver.hpp"
#include "io/artefacts/artefact_names.hpp"
#include "io/artefacts/flow_artefact.hpp"
#include "io/log.hpp"
#include "io/scenario/scenario_window.hpp"
#include "io/stages/internal_step_check.hpp"
#include "io/stages/mission_in_water.hpp"
#include "io/stages/target_in_water.hpp"
#include "io/stages/travel_depth_stages.hpp"
#include "io/artefacts/value_artefact.hpp"
#include "pipeline/stage/stage_main.hpp"

using namespace tideplan;
namespace names = tideplan::artefacts;

namespace {

// The stages of the scenario's mission for the main vehicle, and the greedy legs to compare.
void solve_mission_stages(const Scenario& s, const FlowField& flow, const DepartureWindow& window,
                          const Mission& mission, ValueArtefact& out) {
  {
    Progress progress("solve mission");
    out.mission_stages = solve_mission(flow, mission, s.vehicle.speed_mps, window, s.solver,
                                       [&](double f) { progress.update(f); });
    progress.finish();
  }
  std::size_t reachable = 0;
  for (float v : out.mission_stages.front().seconds) reachable += out.mission_stages.front().reachable(v);
  char buf[200];
  std::snprintf(buf, sizeof buf, "mission: %zu stages, %.1f %% of the launch window's space-time can complete it",
                out.mission_stages.size(), 100.0 * reachable / out.mission_stages.front().seconds.size());
  Log::info(buf);
  if (!s.mission.compare_greedy || mission.sites.empty()) return;
  Progress progress("solve greedy legs");
  out.greedy_legs = solve_greedy_legs(flow, mission, s.vehicle.speed_mps, window, s.solver,
                                      [&](double f) { progress.update(f); });
  progress.finish();
}

// Travel depths (docs/depth.md): the main vehicle's V_k with the choice of depth, and each
// depth held throughout, to compare with; one value.nc pair per depth folder.
void solve_travel_depths(const Scenario& s, const DepartureWindow& window, const TargetDisc& target) {
  const DepthSpec& d = *s.vehicle.depth;
  std::vector<FlowField> flows;
  for (std::size_t k = 0; k < d.travel.count(); ++k) flows.push_back(read_flow(travel_depth_artefact(s, k, names::kFlow)));
  Progress progress("solve choosing the depth, and holding each");
  SolveReport rep;
  std::vector<ValueFunction> fixed;
  std::vector<ValueFunction> chosen =
      solve_depth_value_functions(flows, d.travel, target, s.vehicle.speed_mps, window, s.solver,
                                  [&](double f) { progress.update(f); }, &rep, &fixed);
  progress.finish();
  for (std::size_t k = 0; k < d.travel.count(); ++k) {
    std::size_t reachable = 0, faster = 0;
    for (std::size_t p = 0; p < chosen[k].seconds.size(); ++p) {
      reachable += chosen[k].reachable(chosen[k].seconds[p]);
      faster += chosen[k].seconds[p] < fixed[k].seconds[p] - 1;
    }
    char buf[240];
    std::snprintf(buf, sizeof buf,
                  "depth %s: %.1f %% of space-time reachable choosing the depth (%.1f %% holding it), %.1f %% faster "
                  "for the choice",
                  travel_depth_label(d.travel.depths_m[k]).c_str(), 100.0 * reachable / chosen[k].seconds.size(),
                  100.0 * std::count_if(fixed[k].seconds.begin(), fixed[k].seconds.end(),
                                        [&](float v) { return fixed[k].reachable(v); }) / fixed[k].seconds.size(),
                  100.0 * faster / chosen[k].seconds.size());
    Log::info(buf);
    ValueArtefact a, b;
    a.target = b.target = target;
    a.crs_wkt = b.crs_wkt = flows[k].crs_wkt;
    a.settings = b.settings = s.solver;
    a.by_speed.push_back(std::move(chosen[k]));
    b.by_speed.push_back(std::move(fixed[k]));
    const std::string note = "travel depth " + travel_depth_label(d.travel.depths_m[k]);
    write_values(travel_depth_artefact(s, k, names::kValue), a, {"tideplan-solve", s.name, note + ", choosing the depth"});
    write_values(travel_depth_artefact(s, k, kFixedDepthValue), b, {"tideplan-solve", s.name, note + " held"});
  }
}

void run(const StageContext& ctx) {
  const Scenario& s = ctx.scenario;
  const auto flow_path = s.artefact(names::kFlow);
  const FlowHeader header = read_flow_header(flow_path);
  const std::size_t departures = static_cast<std::size_t>(s.window.duration_s / s.window.departure_step_s) + 1;
  // A mission's stages and greedy legs each hold a value function on departures up to the
  // horizon at the mission step (docs/solver.md), counted here at one minute: the step is
  // rarely finer, and the internal step it follows is not known before the flow is read.
  const DepartureWindow launch = DepartureWindow::from_duration(0, s.window.duration_s, s.window.departure_step_s,
                                                                s.window.arrival_margin_s);
  const std::size_t mission_departures =
      static_cast<std::size_t>(later_stage_window(launch, std::min(launch.step_s, 60.0)).count);
  const std::size_t mission_layers =
      s.mission.enabled() ? (2 * s.mission.sites.size() + 1) * mission_departures : 0;
  // Each speed's value function also keeps its en-route layers (docs/artefacts.md).
  const std::size_t kept = departures + launch.en_route_times().size();
  const std::size_t value_functions =
      s.speeds().size() + (s.vehicle.energy ? 1 + s.vehicle.energy->pareto_time_weights.size() : 0);
  // Travel depths: a flow per depth and two value functions (choosing, holding) each.
  const std::size_t depths = s.vehicle.depth ? s.vehicle.depth->travel.count() : 0;
  s.check_memory(solver_memory_bytes(header.grid, header.times * (1 + depths), kept * (value_functions + 2 * depths) + mission_layers, 1),
                 flow_path.string() + ": grid " + std::to_string(header.grid.nx) + " x " +
                     std::to_string(header.grid.ny) + " x " + std::to_string(header.times) + " times",
                 "use a coarser area.resolution_m or a shorter window");
  const FlowField flow = read_flow(flow_path);
  const DepartureWindow window =
      resolve_window(s, flow.times, read_flow_window_start(flow_path), flow_path.string());
  const TargetDisc target = target_in_water(s, flow);
  // Checked before any solve, so that a site on land fails in a second.
  const std::optional<Mission> mission =
      s.mission.enabled() ? std::optional(mission_in_water(s, flow, window, target)) : std::nullopt;
  Log::info("window " + format_iso8601(window.start) + " + " + format_duration(window.last_departure() - window.start) +
            ", " + std::to_string(window.count) + " departures every " + format_duration(window.step_s) +
            ", grid " + std::to_string(flow.grid.nx) + " x " + std::to_string(flow.grid.ny) + " at " +
            std::to_string(static_cast<int>(flow.grid.dx_m)) + " m");

  warn_of_short_internal_step(s, flow, window);

  ValueArtefact out;
  out.target = target;
  out.crs_wkt = flow.crs_wkt;
  out.settings = s.solver;
  for (double speed : s.speeds()) {
    char label[64];
    std::snprintf(label, sizeof label, "solve %.2f m/s", speed);
    Progress progress(label);
    SolveReport rep;
    out.by_speed.push_back(solve_value_function(flow, target, speed, window, s.solver,
                                                [&](double f) { progress.update(f); }, &rep));
    progress.finish();
    std::size_t reachable = 0;
    for (float v : out.by_speed.back().seconds) reachable += out.by_speed.back().reachable(v);
    char buf[200];
    std::snprintf(buf, sizeof buf, "speed %.2f m/s: %d internal steps of %.0f s, %.1f %% of space-time reachable",
                  speed, rep.internal_steps, rep.internal_step_s,
                  100.0 * reachable / out.by_speed.back().seconds.size());
    Log::info(buf);
    if (rep.refined_nodes) {
      std::snprintf(buf, sizeof buf, "speed %.2f m/s: next to the target also %zu nodes %.0f m apart (solver.target_refinement)",
                    speed, rep.refined_nodes, rep.refined_spacing_m);
      Log::info(buf);
    }
  }
  if (s.vehicle.energy) {
    const RunningCost cost = s.vehicle.energy_cost();
    Progress progress("solve energy");
    SolveReport rep;
    out.energy = solve_value_function(flow, target, cost, window, s.solver, [&](double f) { progress.update(f); }, &rep);
    progress.finish();
    std::size_t reachable = 0;
    for (float v : out.energy->seconds) reachable += out.energy->reachable(v);
    char buf[240];
    std::snprintf(buf, sizeof buf,
                  "energy: %zu speeds %.2f-%.2f m/s at %.1f-%.1f W, time weight %.1f J/s: %d internal steps of %.0f s, "
                  "%.1f %% of space-time reachable",
                  cost.count(), cost.speeds_mps.front(), cost.top_speed(),
                  cost.rates.front() - s.vehicle.energy->time_weight_j_per_s,
                  cost.top_rate() - s.vehicle.energy->time_weight_j_per_s, s.vehicle.energy->time_weight_j_per_s,
                  rep.internal_steps, rep.internal_step_s, 100.0 * reachable / out.energy->seconds.size());
    Log::info(buf);
    for (double weight : s.vehicle.energy->pareto_time_weights) {
      char label[64];
      std::snprintf(label, sizeof label, "solve energy, time weight %g J/s", weight);
      Progress p(label);
      out.pareto.push_back(solve_value_function(flow, target, s.vehicle.energy_cost(weight), window, s.solver,
                                                [&](double f) { p.update(f); }));
      p.finish();
    }
  }
  if (mission) solve_mission_stages(s, flow, window, *mission, out);
  // Before value.nc, so that an up-to-date value.nc means the depths' are too.
  if (s.vehicle.depth) solve_travel_depths(s, window, target);
  write_values(s.artefact(names::kValue), out, {"tideplan-solve", s.name, ""});
  Log::info("wrote " + s.artefact(names::kValue).string());
}

StageFiles files(const Scenario& s) {
  StageFiles io{{s.artefact(names::kFlow)}, {s.artefact(names::kValue)}};
  for (std::size_t k = 0; s.vehicle.depth && k < s.vehicle.depth->travel.count(); ++k) {
    io.inputs.push_back(travel_depth_artefact(s, k, names::kFlow));
    io.outputs.push_back(travel_depth_artefact(s, k, names::kValue));
    io.outputs.push_back(travel_depth_artefact(s, k, kFixedDepthValue));
  }
  return io;
}

}  // namespace

int main(int argc, char** argv) {
  return run_stage(argc, argv, {"tideplan-solve", "Value function V(t, x) of the scenario's target from flow.nc",
                                nullptr, run, files});
}
