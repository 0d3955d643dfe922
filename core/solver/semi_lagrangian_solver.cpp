// The time-dependent back end: V(t, x) at every departure of the window by one backward march
// from the horizon to the window start, each node updated by the semi-Lagrangian step
// (core/solver/semi_lagrangian_step.hpp). The update is monotone and explicit in time, so one
// pass gives the answer; docs/solver.md has the argument. OpenMP splits each step's nodes.
#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "core/errors.hpp"
#include "core/solver/fast_sweeping.hpp"
#include "core/grid/grid_masks.hpp"
#include "core/solver/reach_extension.hpp"
#include "core/solver/semi_lagrangian_step.hpp"
#include "core/solver/target_approach.hpp"
#include "core/solver/value_solver.hpp"
#include "core/flow/water_clearance.hpp"

namespace tideplan {
namespace {

using namespace semi_lagrangian;

struct Schedule {
  std::vector<UtcSeconds> times;  // descending: horizon, ..., window start
};

// Internal times from the horizon back to the window start. Inside the window the step
// divides the departure step; past the last departure it runs on at the same step from it,
// with only the last step before the horizon shorter. Every departure's paths then take the
// same sequence of steps until they reach the horizon, so in a steady current V is the
// same at every departure that arrives in time (a different step over the margin would
// change V by a few seconds there, and t* with it).
Schedule internal_times(const DepartureWindow& w, double dt_target) {
  Schedule s;
  s.times.push_back(w.horizon_end);
  auto split = [&](UtcSeconds from, UtcSeconds to) {  // from > to
    const double span = from - to;
    if (span <= 0) return;
    const int n = std::max(1, static_cast<int>(std::ceil(span / dt_target - 1e-9)));
    for (int k = 1; k <= n; ++k) s.times.push_back(k == n ? to : from - span * k / n);
  };
  const double margin = w.horizon_end - w.last_departure();
  if (margin > 0) {
    const double dt = w.count > 1 ? w.step_s / std::max(1.0, std::ceil(w.step_s / dt_target - 1e-9)) : dt_target;
    const int full = static_cast<int>(std::floor(margin / dt + 1e-9));
    for (int k = full; k >= 0; --k) {
      const UtcSeconds t = w.last_departure() + k * dt;
      if (t < w.horizon_end - 1e-6 * dt) s.times.push_back(t);
    }
  }
  for (int k = w.count - 1; k > 0; --k) split(w.departure(k), w.departure(k - 1));
  return s;
}

// Whether an edge whose ends have clearances a0, b0 at one forecast layer and a1, b1 at the
// next crosses the shoreline (one end in water, the other not) at some time between them,
// the clearance being linear in time.
bool crosses_shore_between(float a0, float a1, float b0, float b1) {
  if ((a0 > 0) != (b0 > 0) || (a1 > 0) != (b1 > 0)) return true;
  // The same at both layers: only when both ends change sides in between, at different times.
  if ((a0 > 0) == (a1 > 0) || (b0 > 0) == (b1 > 0)) return false;
  return a0 / (a0 - a1) != b0 / (b0 - b1);
}

void check_inputs(const FlowField& flow, const TargetDisc& target, double r,
                  const DepartureWindow& w) {
  if (flow.grid.nx < 2 || flow.grid.ny < 2)
    throw InputError("the flow grid needs at least 2 x 2 nodes");
  if (!(r > 0)) throw InputError("vehicle speed must be positive");
  if (w.count < 1 || !(w.step_s > 0) || w.horizon_end < w.last_departure())
    throw InputError("departure window is empty or ends after its horizon");
  if (!flow.grid.contains(target.x_m, target.y_m))
    throw InputError("target centre lies outside the flow grid");
  if (flow.times.size() > 1) {
    const double tol = 1.0;
    if (w.start < flow.first_time() - tol || w.horizon_end > flow.last_time() + tol)
      throw InputError("departure window " + format_iso8601(w.start) + " to " +
                       format_iso8601(w.horizon_end) + " lies outside the forecast, which covers " +
                       format_iso8601(flow.first_time()) + " to " + format_iso8601(flow.last_time()));
  }
}

// Bounds V(t, .) of the march by flown approaches from the nodes next to the disc
// (core/solver/target_approach.hpp); laws: each node's best law at the previous time, updated.
// The wide search runs at every fourth time of a node, staggered over the nodes by `slot` (a
// count of approach times from the horizon, so that times skipped in weak currents do not
// shift it).
void fly_approaches(const TargetApproach& approach, UtcSeconds t, double cap, long slot,
                    const std::vector<LaterLayer>& later, const std::vector<float>& clearance,
                    const std::vector<float>& heading_x, const std::vector<float>& heading_y,
                    std::vector<ApproachLaw>& laws, std::vector<float>& now, int threads) {
  const PlaneGrid& g = approach.grid();
  const std::vector<std::size_t>& nodes = approach.nodes();
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (std::size_t m = 0; m < nodes.size(); ++m) {
    const std::size_t p = nodes[m];
    const float bound = now[p];
    // Not where the march cannot arrive before the horizon: a flight there would last until it.
    if (!(clearance[p] > 0) || bound < 0 || !(bound < cap)) continue;
    std::vector<ApproachLaw> seeds{laws[m]};
    if (std::isfinite(heading_x[p]))  // the march's own heading, as a law without a turn
      seeds.push_back({std::atan2(heading_y[p], heading_x[p]) * 180 / std::numbers::pi, 0.0, true});
    ApproachLaw law;
    const double c = approach.best_cost(t, g.x(static_cast<int>(p % g.nx)), g.y(static_cast<int>(p / g.nx)), bound,
                                        cap, seeds, (slot + static_cast<long>(m)) % 4 == 0, &law, later);
    laws[m] = c < bound ? law : ApproachLaw{};
    if (c < bound) now[p] = static_cast<float>(c);
  }
}

}  // namespace

double step_length_m(const SolverSettings& s, const PlaneGrid& g) {
  return std::min(s.max_step_length_m, s.max_step_cells * std::min(g.dx_m, g.dy_m));
}

double unreachable_value_for(const DepartureWindow& w, const SolverSettings& s) {
  if (s.unreachable_s > 0) return s.unreachable_s;
  return std::max(86400.0, 10.0 * (w.horizon_end - w.start));
}

double internal_step_s(const FlowField& flow, double speed_mps, const DepartureWindow& window,
                       const SolverSettings& settings) {
  const double target = settings.internal_step_s > 0 ? settings.internal_step_s
                                                     : step_length_m(settings, flow.grid) / (speed_mps + flow.max_speed_mps());
  return window.count > 1 ? window.step_s / std::max(1.0, std::ceil(window.step_s / target - 1e-9)) : target;
}

double solver_memory_bytes(const PlaneGrid& g, std::size_t flow_times, std::size_t departures,
                           std::size_t speeds) {
  // Flow: u, v, clearance (3 x 4) and obstacle (1) per layer; value: 4 per departure and speed;
  // working layers: V later/now, 4 currents, heading, clearance now/later (9 x 4) and 4 masks.
  return double(g.size()) * (13.0 * flow_times + 4.0 * departures * speeds + 40.0);
}

namespace {

ValueFunction march(const FlowField& flow, const TargetDisc& target, const RunningCost& cost,
                    const DepartureWindow& window, const SolverSettings& settings, const ProgressFn& progress,
                    SolveReport* report, const TargetValue& target_value) {
  cost.check();
  check_inputs(flow, target, cost.top_speed(), window);
  const bool valued_target = static_cast<bool>(target_value);
  if (valued_target && (flow.times.size() < 2 || settings.terminal != TerminalCondition::unreachable))
    throw InputError("a target value that depends on the arrival time needs a forecast with several times and "
                     "the 'unreachable' terminal condition (a steady solve has no arrival time)");
  // The vehicle choosing its speed: a Step per candidate speed (update_node_choosing_speed).
  const bool choosing_speed = !cost.is_minimum_time();
  if (choosing_speed && (flow.times.size() < 2 || settings.terminal != TerminalCondition::unreachable || valued_target))
    throw InputError("a running cost other than time needs a forecast with several times and the 'unreachable' "
                     "terminal condition, and a target without a value (no steady or multi-stage energy solve yet)");
  if (cost.count() > std::size_t(kMaxSpeeds))
    throw InputError("at most " + std::to_string(kMaxSpeeds) + " candidate speeds");
  const PlaneGrid& g = flow.grid;
  const std::size_t n = g.size();
  const double r = cost.top_speed();
  // The cost of a second at the top speed prices the time left: the cap, and M (1 for time).
  const double c_top = cost.top_rate();
  const double M = unreachable_value_for(window, settings) * c_top;

  ValueFunction out;
  out.grid = g;
  out.departures = window.departures();
  out.speed_mps = r;
  out.unreachable_s = M;
  if (choosing_speed) out.cost = cost;
  out.horizon_end = window.horizon_end;
  out.seconds.assign(n * window.count, static_cast<float>(M));
  out.en_route_times = window.en_route_times();
  out.en_route_seconds.assign(n * out.en_route_times.size(), static_cast<float>(M));

  // Inside the disc V = 0; the working layers mark its nodes (kInTarget) instead.
  std::vector<std::uint8_t> in_target(n);
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) in_target[g.index(i, j)] = target.contains(g.x(i), g.y(j));

  const bool capped = settings.terminal == TerminalCondition::unreachable && flow.times.size() > 1;
  auto cap_at = [&](UtcSeconds t) { return capped ? c_top * (window.horizon_end - t) : double(kInvalid); };
  // Float rounding of values of order 1e4 s is ~1e-3 s; anything this close to the time left
  // is "cannot make it".
  const double tolerance = 0.5;
  // Kept layer k: departure k, or en-route time k - count; `edge_v` the shore points' values.
  auto publish_into = [&](std::size_t k, UtcSeconds t, const std::vector<float>& v, const std::vector<float>* edge_v,
                          double cap) {
    float* dst = k < std::size_t(window.count) ? out.layer(k) : out.en_route_seconds.data() + (k - window.count) * n;
    if (edge_v) {
      float* shore_dst = out.shore_seconds.data() + k * out.shore_edges.size();
      for (std::size_t e = 0; e < out.shore_edges.size(); ++e) {
        const float a = (*edge_v)[out.shore_edges[e]];
        shore_dst[e] = a >= 0 && a < cap - tolerance ? a : static_cast<float>(M);
      }
    }
    const double on_target = valued_target ? std::max(0.0, target_value(t)) : 0.0;
    // In the disc the vehicle has arrived: no time left is needed unless the disc has a value.
    const float target_v = on_target <= 0 ? 0.0f : on_target < cap - tolerance ? static_cast<float>(on_target)
                                                                               : static_cast<float>(M);
    for (std::size_t p = 0; p < n; ++p)
      dst[p] = in_target[p] ? target_v : (v[p] < cap - tolerance ? v[p] : static_cast<float>(M));
  };

  std::vector<float> u0, v0, uh, vh;
  std::vector<std::uint8_t> obstacle;
  std::vector<float> steady_clearance;
  auto steady_at = [&](UtcSeconds t, SteadyReport& sr) {
    flow.currents_at(t, u0, v0);
    flow.obstacles_at(t, obstacle);
    flow.clearances_at(t, steady_clearance);
    std::vector<float> v = solve_steady_value(g, u0.data(), v0.data(), obstacle.data(), target, r,
                                              M, settings, &sr, steady_clearance.data());
    for (std::size_t p = 0; p < n; ++p) {
      if (in_target[p]) v[p] = kInTarget;
      else if (!(v[p] < 0.5 * M)) v[p] = kInvalid;
    }
    return v;
  };

  SolveReport rep;
  rep.unreachable_s = M;
  if (flow.times.size() == 1) {
    // A single forecast time: the current never changes, V is the steady solution.
    SteadyReport sr;
    const std::vector<float> v = steady_at(flow.first_time(), sr);
    for (std::size_t k = 0; k < out.kept_layers(); ++k) publish_into(k, out.kept_time(k), v, nullptr, kInvalid);
    rep.steady_sweeps = sr.sweeps;
    if (report) *report = rep;
    if (progress) progress(1.0);
    return out;
  }

  std::vector<float> later(n, kInvalid), now(n, kInvalid);
  // The shore points' values (core/solver/shore_points.hpp); at the horizon those of the
  // water around them (0), or, after a steady solve, none: the cut cells then interpolate
  // over their water corners alone for the first step.
  const std::size_t edges = edge_count(g);
  std::vector<float> edge_later(edges, kInvalid), edge_now(edges, kInvalid);
  if (settings.terminal == TerminalCondition::hold_last) {
    SteadyReport sr;
    later = steady_at(window.horizon_end, sr);
    rep.steady_sweeps = sr.sweeps;
  } else {
    flow.obstacles_at(window.horizon_end, obstacle);
    for (std::size_t p = 0; p < n; ++p) later[p] = in_target[p] ? kInTarget : obstacle[p] ? kInvalid : 0.0f;
    std::fill(edge_later.begin(), edge_later.end(), 0.0f);
  }

  const double vmax = flow.max_speed_mps();
  const double dt_target =
      settings.internal_step_s > 0 ? settings.internal_step_s : step_length_m(settings, g) / (r + vmax);
  const Schedule schedule = internal_times(window, dt_target);
  const int steps = static_cast<int>(schedule.times.size()) - 1;
  rep.internal_steps = steps;
  rep.internal_step_s = steps > 0 ? (schedule.times.front() - schedule.times.back()) / steps : 0;

  std::vector<float> heading_x(n, std::numeric_limits<float>::quiet_NaN()), heading_y(n, 0.0f);
  std::vector<std::uint8_t> near_obstacle, may_reach, reachable(n), shore(n);
  std::vector<float> clearance_now, clearance_later;
  flow.clearances_at(schedule.times.front(), clearance_later);
  const double cell = std::min(g.dx_m, g.dy_m);
  // The shore points kept: every edge the shoreline crosses at some time of the march.
  {
    const std::size_t k0 = flow.bracket(window.start).k0, k1 = flow.bracket(window.horizon_end).k1;
    std::vector<std::uint8_t> crossed(edges, 0);
    std::vector<float> c0, c1;
    flow.clearances_at(flow.times[k0], c0);
    for (std::size_t k = k0; k <= k1; ++k) {
      flow.clearances_at(flow.times[k], c1);  // k0: the first layer against itself
      for (std::size_t e = 0; e < edges; ++e) {
        std::size_t a, b;
        edge_nodes(g, e, a, b);
        crossed[e] |= crosses_shore_between(c0[a], c1[a], c0[b], c1[b]);
      }
      std::swap(c0, c1);
    }
    for (std::size_t e = 0; e < edges; ++e)
      if (crossed[e]) out.shore_edges.push_back(static_cast<std::uint32_t>(e));
    out.shore_seconds.assign(out.kept_layers() * out.shore_edges.size(), static_cast<float>(M));
  }
  int next_departure = window.count - 1;
  // The schedule holds every en-route time (the margin is stepped by divisors of the
  // departure step from the last departure); they come first, latest first.
  int next_en_route = static_cast<int>(out.en_route_times.size()) - 1;
  auto publish_if_kept = [&](UtcSeconds t, const std::vector<float>& v, const std::vector<float>& edge_v) {
    while (next_en_route >= 0 && std::fabs(out.en_route_times[next_en_route] - t) < 1e-3) {
      publish_into(window.count + next_en_route, t, v, &edge_v, cap_at(t));
      --next_en_route;
    }
    while (next_departure >= 0 && std::fabs(window.departure(next_departure) - t) < 1e-6) {
      publish_into(next_departure, t, v, &edge_v, cap_at(t));
      --next_departure;
    }
  };
  publish_if_kept(schedule.times.front(), later, edge_later);

  const int threads = settings.threads > 0 ? settings.threads : omp_get_max_threads();
  ApproachOptions approach_options;
  approach_options.reach_m = settings.approach_reach_m;
  approach_options.cost_rate = c_top;  // flown at the top speed (docs/solver.md, "Energy")
  const TargetApproach approach(flow, target, r, valued_target ? &target_value : nullptr, approach_options, vmax);
  const bool approaches = settings.approach_reach_m > 0 && !approach.nodes().empty();
  std::vector<Step> by_speed;
  by_speed.reserve(cost.count());
  // Each point's speed at the later step (kSpeedUnknown: none yet).
  std::vector<std::uint8_t> node_speed(choosing_speed ? n : 0, kSpeedUnknown),
      edge_speed(choosing_speed ? edges : 0, kSpeedUnknown);
  UtcSeconds last_approach = schedule.times.front();
  std::vector<ApproachLaw> approach_laws(approach.nodes().size());
  auto is_departure = [&](UtcSeconds t) {
    return next_departure >= 0 && std::fabs(window.departure(next_departure) - t) < 1e-6;
  };
  for (int k = 0; k < steps; ++k) {
    const UtcSeconds t1 = schedule.times[k], t = schedule.times[k + 1];
    const double dt = t1 - t;
    flow.currents_at(t, u0, v0);
    flow.currents_at(t + 0.5 * dt, uh, vh);
    flow.clearances_at(t, clearance_now);
    const int reach_cells = 2 + static_cast<int>(std::ceil((r + vmax) * dt / cell));
    // Nodes whose step may touch an obstacle: within a step of a node that is in one or
    // whose cell the shoreline may cross.
    for (std::size_t p = 0; p < n; ++p) shore[p] = clearance_now[p] < cell;
    dilate_mask(g, shore.data(), reach_cells, near_obstacle);
    const double later_cap = cap_at(t1);
#pragma omp parallel for num_threads(threads)
    for (std::size_t p = 0; p < n; ++p) reachable[p] = later[p] < later_cap - tolerance;
    dilate_mask(g, reachable.data(), reach_cells, may_reach);
    // The disc itself may hold no node (a target smaller than a cell): nodes that can
    // arrive within one step are within reach however coarse the grid.
    const double arrival_reach = (r + vmax) * dt + target.radius_m + std::max(g.dx_m, g.dy_m);
    const int i0 = std::max(0, static_cast<int>(std::floor(g.fi(target.x_m - arrival_reach))));
    const int i1 = std::min(g.nx - 1, static_cast<int>(std::ceil(g.fi(target.x_m + arrival_reach))));
    const int j0 = std::max(0, static_cast<int>(std::floor(g.fj(target.y_m - arrival_reach))));
    const int j1 = std::min(g.ny - 1, static_cast<int>(std::ceil(g.fj(target.y_m + arrival_reach))));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i)
        if (target.distance_to_centre(g.x(i), g.y(j)) <= arrival_reach) may_reach[g.index(i, j)] = 1;
    if (capped) extend_beyond_reach(g, later, reachable, static_cast<float>(later_cap), static_cast<float>(c_top / (r + vmax)), 2);

    Step s{g, later.data(), u0.data(), v0.data(), uh.data(), vh.data(), clearance_now.data(),
           clearance_later.data(), near_obstacle.data(), may_reach.data(), dt, r, vmax, target,
           disc_zone_m2(g, target), 1 / g.dx_m, 1 / g.dy_m, cap_at(t), tolerance, k};
    s.target_value = valued_target ? &target_value : nullptr;
    s.t = t;
    s.edge_later = edge_later.data();
    s.top_rate = c_top;
    s.later_cap = later_cap;
    by_speed.clear();
    for (std::size_t c = 0; choosing_speed && c < cost.count(); ++c) {
      by_speed.push_back(s);
      by_speed.back().r = cost.speeds_mps[c];
      by_speed.back().cost_rate = cost.rates[c];
    }
    const int speeds = static_cast<int>(cost.count());
#pragma omp parallel for schedule(dynamic, 4) num_threads(threads)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const std::size_t p = g.index(i, j);
        if (in_target[p]) now[p] = kInTarget;
        else if (!choosing_speed) now[p] = update_node(s, i, j, heading_x[p], heading_y[p]);
        else  // every candidate speed every 32nd step, staggered over the grid (bench_energy: every 16th
              // 6 % slower, every 8th 14 %, E the same within 0.001 % on average, 0.6 % at most)
          now[p] = update_node_choosing_speed(by_speed.data(), speeds, i, j, heading_x[p], heading_y[p],
                                              node_speed[p], (k + i + j) % 32 == 0);
      }
    // Shore points: only edges with an end within a cell of the shore can cross it.
#pragma omp parallel for schedule(dynamic, 256) num_threads(threads)
    for (std::size_t e = 0; e < edges; ++e) {
      std::size_t a, b;
      edge_nodes(g, e, a, b);
      if (!(shore[a] || shore[b])) edge_now[e] = kInvalid;
      else if (!choosing_speed) edge_now[e] = update_shore_point(s, e);
      else edge_now[e] = update_shore_point_choosing_speed(by_speed.data(), speeds, e, edge_speed[e], (k + e) % 8 == 0);
    }
    if (approaches && (is_departure(t) || last_approach - t >= settings.approach_every_s - 1e-6) &&
        approach.strong_current(t, std::min(t + cap_at(t), t + 7200.0))) {
      last_approach = t;
      // The departure layers already marched within half an hour after t.
      std::vector<LaterLayer> later_layers;
      for (int d = next_departure + 1; d < window.count && window.departure(d) <= t + 1800; ++d)
        if (window.departure(d) > t + 1e-6) later_layers.push_back({window.departure(d), out.layer(d), static_cast<float>(M)});
      const long slot = std::lround((window.horizon_end - t) / settings.approach_every_s);
      fly_approaches(approach, t, cap_at(t) - tolerance, slot, later_layers, clearance_now, heading_x, heading_y,
                     approach_laws, now, threads);
    }
    std::swap(now, later);
    std::swap(edge_now, edge_later);
    std::swap(clearance_now, clearance_later);
    publish_if_kept(t, later, edge_later);
    if (progress) progress(double(k + 1) / steps);
  }
  if (next_en_route >= 0) throw std::logic_error("an en-route time is missing from the solver's schedule");
  if (report) *report = rep;
  return out;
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
