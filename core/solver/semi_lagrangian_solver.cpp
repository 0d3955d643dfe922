// The time-dependent back end: V(t, x) at every departure of the window by one backward march
// from the horizon to the window start (core/solver/layer_march.hpp), or, for a forecast with a
// single time, the steady solution at every departure.
#include <algorithm>
#include <cmath>

#include "core/solver/layer_march.hpp"
#include "core/solver/target_refinement.hpp"
#include "core/solver/value_solver.hpp"

namespace tideplan {

double step_length_m(const SolverSettings& s, const PlaneGrid& g, bool has_obstacles) {
  if (!has_obstacles) return s.max_step_length_m;
  return std::min(s.max_step_length_m, s.max_step_cells * std::min(g.dx_m, g.dy_m));
}

double unreachable_value_for(const DepartureWindow& w, const SolverSettings& s) {
  if (s.unreachable_s > 0) return s.unreachable_s;
  return std::max(86400.0, 10.0 * (w.horizon_end - w.start));
}

namespace {
// The step asked for: settings' internal_step_s, or the time of one longest move at the top
// speed plus the strongest current vmax_mps.
double step_target_s(const FlowField& flow, const SolverSettings& settings, double speed_mps, double vmax_mps) {
  if (settings.internal_step_s > 0) return settings.internal_step_s;
  return step_length_m(settings, flow.grid, flow.has_obstacles()) / (speed_mps + vmax_mps);
}
}  // namespace

double internal_step_s(const FlowField& flow, double speed_mps, const DepartureWindow& window,
                       const SolverSettings& settings) {
  const double target = step_target_s(flow, settings, speed_mps, flow.max_speed_mps());
  return window.count > 1 ? window.step_s / std::max(1.0, std::ceil(window.step_s / target - 1e-9)) : target;
}

double solver_memory_bytes(const PlaneGrid& g, std::size_t flow_times, std::size_t departures,
                           std::size_t speeds) {
  // Flow: u, v, clearance (3 x 4) and obstacle (1) per layer; value: 4 per departure and speed;
  // working layers: V later/now, 4 currents, heading, clearance now/later (9 x 4) and 4 masks.
  return double(g.size()) * (13.0 * flow_times + 4.0 * departures * speeds + 40.0);
}

MarchPlan march_plan(const FlowField& flow, const TargetDisc& target, const RunningCost& cost,
                     const DepartureWindow& window, const SolverSettings& settings, const TargetValue& target_value,
                     double vmax_mps) {
  MarchPlan plan{target, cost, window, settings, target_value, {}, 0, vmax_mps};
  check_march_inputs(flow, plan);
  // The cost of a second at the top speed prices the time left: the cap, and M (1 for time).
  plan.unreachable = unreachable_value_for(window, settings) * cost.top_rate();
  plan.times = internal_times(window, step_target_s(flow, settings, cost.top_speed(), vmax_mps));
  return plan;
}

namespace {

using namespace semi_lagrangian;

// A forecast with a single time: the current never changes, V is the steady solution.
ValueFunction steady_value_function(const FlowField& flow, const MarchPlan& plan, SolveReport& rep) {
  const PlaneGrid& g = flow.grid;
  const std::size_t n = g.size();
  const double M = plan.unreachable;
  std::vector<float> u, v, clearance;
  std::vector<std::uint8_t> obstacle;
  flow.currents_at(flow.first_time(), u, v);
  flow.obstacles_at(flow.first_time(), obstacle);
  flow.clearances_at(flow.first_time(), clearance);
  SteadyReport sr;
  const std::vector<float> steady = solve_steady_value(g, u.data(), v.data(), obstacle.data(), plan.target,
                                                       plan.cost.top_speed(), M, plan.settings, &sr, clearance.data());
  rep.steady_sweeps = sr.sweeps;
  ValueFunction out;
  out.grid = g;
  out.departures = plan.window.departures();
  out.speed_mps = plan.cost.top_speed();
  out.unreachable_s = M;
  out.horizon_end = plan.window.horizon_end;
  out.en_route_times = plan.window.en_route_times();
  std::vector<float> layer(n);
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const std::size_t p = g.index(i, j);
      layer[p] = plan.target.contains(g.x(i), g.y(j)) ? 0.0f : steady[p] < 0.5 * M ? steady[p] : static_cast<float>(M);
    }
  for (std::size_t k = 0; k < out.departures.size(); ++k) out.seconds.insert(out.seconds.end(), layer.begin(), layer.end());
  for (std::size_t k = 0; k < out.en_route_times.size(); ++k)
    out.en_route_seconds.insert(out.en_route_seconds.end(), layer.begin(), layer.end());
  return out;
}

ValueFunction march(const FlowField& flow, const TargetDisc& target, const RunningCost& cost,
                    const DepartureWindow& window, const SolverSettings& settings, const ProgressFn& progress,
                    SolveReport* report, const TargetValue& target_value) {
  const MarchPlan plan = march_plan(flow, target, cost, window, settings, target_value, flow.max_speed_mps());
  SolveReport rep;
  rep.unreachable_s = plan.unreachable;
  if (flow.times.size() == 1) {
    ValueFunction out = steady_value_function(flow, plan, rep);
    if (report) *report = rep;
    if (progress) progress(1.0);
    return out;
  }
  const std::unique_ptr<TargetRefinement> near_target = TargetRefinement::make(flow, plan);
  // Where the fine grid marches next to the disc, the flown approaches run there: the main
  // grid's nodes within their reach take the fine grid's values.
  MarchPlan main_plan = plan;
  if (near_target) main_plan.settings.approach_reach_m = 0;
  LayerMarch m(flow, main_plan);
  const int steps = m.steps();
  rep.internal_steps = steps;
  rep.internal_step_s = steps > 0 ? (plan.times.front() - plan.times.back()) / steps : 0;
  for (int k = 0; k < steps; ++k) {
    m.step(k);
    if (near_target) near_target->step(k, m);
    m.finish(k);
    if (near_target) near_target->finish(k);
    if (progress) progress(double(k + 1) / steps);
  }
  rep.steady_sweeps = m.steady_sweeps();
  if (near_target) rep.refined_nodes = near_target->fine_grid().size(), rep.refined_spacing_m = near_target->fine_grid().dx_m;
  if (report) *report = rep;
  return m.take();
}

}  // namespace

ValueFunction solve_value_function(const FlowField& flow, const TargetDisc& target, double speed_mps,
                                   const DepartureWindow& window, const SolverSettings& settings,
                                   const ProgressFn& progress, SolveReport* report, const TargetValue& target_value) {
  return march(flow, target, RunningCost::minimum_time(speed_mps), window, settings, progress, report, target_value);
}

ValueFunction solve_value_function(const FlowField& flow, const TargetDisc& target, const RunningCost& cost,
                                   const DepartureWindow& window, const SolverSettings& settings,
                                   const ProgressFn& progress, SolveReport* report) {
  return march(flow, target, cost, window, settings, progress, report, {});
}

}  // namespace tideplan
