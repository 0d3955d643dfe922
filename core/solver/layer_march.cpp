// The backward march of one value function, a step at a time (layer_march.hpp). Each node is
// updated by the semi-Lagrangian step (core/solver/semi_lagrangian_step.hpp); the update is
// monotone and explicit in time, so one pass gives the answer (docs/solver.md). OpenMP splits
// each step's nodes.
#include "core/solver/layer_march.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/errors.hpp"
#include "core/flow/water_clearance.hpp"
#include "core/grid/grid_masks.hpp"
#include "core/solver/fast_sweeping.hpp"
#include "core/solver/reach_extension.hpp"

namespace tideplan {

using namespace semi_lagrangian;

namespace {

// Whether an edge whose ends have clearances a0, b0 at one forecast layer and a1, b1 at the
// next crosses the shoreline (one end in water, the other not) at some time between them,
// the clearance being linear in time.
bool crosses_shore_between(float a0, float a1, float b0, float b1) {
  if ((a0 > 0) != (b0 > 0) || (a1 > 0) != (b1 > 0)) return true;
  // The same at both layers: only when both ends change sides in between, at different times.
  if ((a0 > 0) == (a1 > 0) || (b0 > 0) == (b1 > 0)) return false;
  return a0 / (a0 - a1) != b0 / (b0 - b1);
}

// Bounds V(t, .) of the march by flown approaches from the nodes next to the disc
// (core/solver/target_approach.hpp); laws: each node's best law at the previous time, updated.
// The wide search runs at every fourth time of a node, staggered over the nodes by `slot` (a
// count of approach times from the horizon, so that times skipped in weak currents do not
// shift it), and at every time within kWideEveryTimeWithin_m of the disc's edge.
constexpr double kWideEveryTimeWithin_m = 150;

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
    const double x = g.x(static_cast<int>(p % g.nx)), y = g.y(static_cast<int>(p / g.nx));
    const bool wide = (slot + static_cast<long>(m)) % 4 == 0 ||
                      approach.target().distance_to_centre(x, y) - approach.target().radius_m < kWideEveryTimeWithin_m;
    const double c = approach.best_cost(t, x, y, bound, cap, seeds, wide, &law, later);
    laws[m] = c < bound ? law : ApproachLaw{};
    if (c < bound) now[p] = static_cast<float>(c);
  }
}

}  // namespace

std::vector<UtcSeconds> internal_times(const DepartureWindow& w, double dt_target) {
  std::vector<UtcSeconds> times{w.horizon_end};
  auto split = [&](UtcSeconds from, UtcSeconds to) {  // from > to
    const double span = from - to;
    if (span <= 0) return;
    const int n = std::max(1, static_cast<int>(std::ceil(span / dt_target - 1e-9)));
    for (int k = 1; k <= n; ++k) times.push_back(k == n ? to : from - span * k / n);
  };
  const double margin = w.horizon_end - w.last_departure();
  if (margin > 0) {
    const double dt = w.count > 1 ? w.step_s / std::max(1.0, std::ceil(w.step_s / dt_target - 1e-9)) : dt_target;
    const int full = static_cast<int>(std::floor(margin / dt + 1e-9));
    for (int k = full; k >= 0; --k) {
      const UtcSeconds t = w.last_departure() + k * dt;
      if (t < w.horizon_end - 1e-6 * dt) times.push_back(t);
    }
  }
  for (int k = w.count - 1; k > 0; --k) split(w.departure(k), w.departure(k - 1));
  return times;
}

void check_march_inputs(const FlowField& flow, const MarchPlan& plan) {
  const DepartureWindow& w = plan.window;
  plan.cost.check();
  if (flow.grid.nx < 2 || flow.grid.ny < 2) throw InputError("the flow grid needs at least 2 x 2 nodes");
  if (!(plan.cost.top_speed() > 0)) throw InputError("vehicle speed must be positive");
  if (w.count < 1 || !(w.step_s > 0) || w.horizon_end < w.last_departure())
    throw InputError("departure window is empty or ends after its horizon");
  if (!flow.grid.contains(plan.target.x_m, plan.target.y_m))
    throw InputError("target centre lies outside the flow grid");
  if (flow.times.size() > 1) {
    const double tol = 1.0;
    if (w.start < flow.first_time() - tol || w.horizon_end > flow.last_time() + tol)
      throw InputError("departure window " + format_iso8601(w.start) + " to " + format_iso8601(w.horizon_end) +
                       " lies outside the forecast, which covers " + format_iso8601(flow.first_time()) + " to " +
                       format_iso8601(flow.last_time()));
  }
  const bool valued_target = static_cast<bool>(plan.target_value);
  if (valued_target && (flow.times.size() < 2 || plan.settings.terminal != TerminalCondition::unreachable))
    throw InputError("a target value that depends on the arrival time needs a forecast with several times and "
                     "the 'unreachable' terminal condition (a steady solve has no arrival time)");
  if (!plan.cost.is_minimum_time() &&
      (flow.times.size() < 2 || plan.settings.terminal != TerminalCondition::unreachable || valued_target))
    throw InputError("a running cost other than time needs a forecast with several times and the 'unreachable' "
                     "terminal condition, and a target without a value (no steady or multi-stage energy solve yet)");
  if (plan.cost.count() > std::size_t(kMaxSpeeds))
    throw InputError("at most " + std::to_string(kMaxSpeeds) + " candidate speeds");
}

LayerMarch::LayerMarch(const FlowField& flow, const MarchPlan& plan)
    : flow_(flow),
      plan_(plan),
      g_(flow.grid),
      n_(flow.grid.size()),
      edges_(edge_count(flow.grid)),
      valued_target_(static_cast<bool>(plan.target_value)),
      choosing_speed_(!plan.cost.is_minimum_time()),
      capped_(plan.settings.terminal == TerminalCondition::unreachable && flow.times.size() > 1),
      r_(plan.cost.top_speed()),
      c_top_(plan.cost.top_rate()),
      vmax_(flow.max_speed_mps()),
      threads_(plan.settings.threads > 0 ? plan.settings.threads : omp_get_max_threads()),
      // flown at the top speed, priced at its rate (docs/solver.md, "Energy")
      approach_(flow, plan.target, plan.cost.top_speed(), plan.target_value ? &plan.target_value : nullptr,
                flown_approach_options(plan.settings, plan.cost.top_rate()), vmax_) {
  const DepartureWindow& window = plan.window;
  const double M = plan.unreachable;
  out_.grid = g_;
  out_.departures = window.departures();
  out_.speed_mps = r_;
  out_.unreachable_s = M;
  if (choosing_speed_) out_.cost = plan.cost;
  out_.horizon_end = window.horizon_end;
  out_.seconds.assign(n_ * window.count, static_cast<float>(M));
  out_.en_route_times = window.en_route_times();
  out_.en_route_seconds.assign(n_ * out_.en_route_times.size(), static_cast<float>(M));

  // Inside the disc V = 0; the working layers mark its nodes (kInTarget) instead.
  in_target_.assign(n_, 0);
  for (int j = 0; j < g_.ny; ++j)
    for (int i = 0; i < g_.nx; ++i) in_target_[g_.index(i, j)] = plan.target.contains(g_.x(i), g_.y(j));

  later_.assign(n_, kInvalid);
  now_.assign(n_, kInvalid);
  // The shore points' values (core/solver/shore_points.hpp); at the horizon those of the
  // water around them (0), or, after a steady solve, none: the cut cells then interpolate
  // over their water corners alone for the first step.
  edge_later_.assign(edges_, kInvalid);
  edge_now_.assign(edges_, kInvalid);
  std::vector<std::uint8_t> obstacle;
  if (plan.settings.terminal == TerminalCondition::hold_last) {
    std::vector<float> steady_clearance;
    flow.currents_at(window.horizon_end, u0_, v0_);
    flow.obstacles_at(window.horizon_end, obstacle);
    flow.clearances_at(window.horizon_end, steady_clearance);
    SteadyReport sr;
    later_ = solve_steady_value(g_, u0_.data(), v0_.data(), obstacle.data(), plan.target, r_, M, plan.settings,
                                &sr, steady_clearance.data());
    steady_sweeps_ = sr.sweeps;
    for (std::size_t p = 0; p < n_; ++p) {
      if (in_target_[p]) later_[p] = kInTarget;
      else if (!(later_[p] < 0.5 * M)) later_[p] = kInvalid;
    }
  } else {
    flow.obstacles_at(window.horizon_end, obstacle);
    for (std::size_t p = 0; p < n_; ++p) later_[p] = in_target_[p] ? kInTarget : obstacle[p] ? kInvalid : 0.0f;
    std::fill(edge_later_.begin(), edge_later_.end(), 0.0f);
  }

  heading_x_.assign(n_, std::numeric_limits<float>::quiet_NaN());
  heading_y_.assign(n_, 0.0f);
  reachable_.assign(n_, 0);
  shore_.assign(n_, 0);
  flow.clearances_at(plan.times.front(), clearance_later_);
  // The shore points kept: every edge the shoreline crosses at some time of the march.
  {
    const std::size_t k0 = flow.bracket(window.start).k0, k1 = flow.bracket(window.horizon_end).k1;
    std::vector<std::uint8_t> crossed(edges_, 0);
    std::vector<float> c0, c1;
    flow.clearances_at(flow.times[k0], c0);
    for (std::size_t k = k0; k <= k1; ++k) {
      flow.clearances_at(flow.times[k], c1);  // k0: the first layer against itself
      for (std::size_t e = 0; e < edges_; ++e) {
        std::size_t a, b;
        edge_nodes(g_, e, a, b);
        crossed[e] |= crosses_shore_between(c0[a], c1[a], c0[b], c1[b]);
      }
      std::swap(c0, c1);
    }
    for (std::size_t e = 0; e < edges_; ++e)
      if (crossed[e]) out_.shore_edges.push_back(static_cast<std::uint32_t>(e));
    out_.shore_seconds.assign(out_.kept_layers() * out_.shore_edges.size(), static_cast<float>(M));
  }
  next_departure_ = window.count - 1;
  // The en-route times, latest first, each from the internal times around it (publish_into).
  next_en_route_ = static_cast<int>(out_.en_route_times.size()) - 1;
  publish_if_kept(plan.times.front(), plan.times.front());

  approaches_ = plan.settings.approach_reach_m > 0 && !approach_.nodes().empty();
  // Each point's speed at the later step (kSpeedUnknown: none yet).
  node_speed_.assign(choosing_speed_ ? n_ : 0, kSpeedUnknown);
  edge_speed_.assign(choosing_speed_ ? edges_ : 0, kSpeedUnknown);
  last_approach_ = plan.times.front();
  approach_laws_.resize(approach_.nodes().size());
}

double LayerMarch::cap_at(UtcSeconds t) const {
  return capped_ ? c_top_ * (plan_.window.horizon_end - t) : double(kInvalid);
}

bool LayerMarch::is_departure(UtcSeconds t) const {
  return next_departure_ >= 0 && std::fabs(plan_.window.departure(next_departure_) - t) < 1e-6;
}

// Kept layer k (departure k, or en-route time k - count) at time t: V of the step just taken
// (later_, at `t1`), or, for an en-route time between the march's internal times, the blend
// linear in time of it and the step before's (now_, at `t0`), where both can still arrive
// (the reachable front's cells, which one of them cannot, hold M).
void LayerMarch::publish_into(std::size_t k, UtcSeconds t, UtcSeconds t0, UtcSeconds t1) {
  const DepartureWindow& window = plan_.window;
  const float M = static_cast<float>(plan_.unreachable);
  const double cap = cap_at(t), cap0 = cap_at(t0), cap1 = cap_at(t1);
  const bool blend = std::fabs(t - t1) >= 1e-3;
  const float w0 = blend ? static_cast<float>((t - t1) / (t0 - t1)) : 0.0f, w1 = 1.0f - w0;
  auto value = [&](float a0, float a1) {
    if (!(a1 >= 0 && a1 < cap1 - kTolerance)) return M;
    if (!blend) return a1 < cap - kTolerance ? a1 : M;
    if (!(a0 >= 0 && a0 < cap0 - kTolerance)) return M;
    const float v = w0 * a0 + w1 * a1;
    return v < cap - kTolerance ? v : M;
  };
  float* dst = k < std::size_t(window.count) ? out_.layer(k) : out_.en_route_seconds.data() + (k - window.count) * n_;
  float* shore_dst = out_.shore_seconds.data() + k * out_.shore_edges.size();
  for (std::size_t e = 0; e < out_.shore_edges.size(); ++e)
    shore_dst[e] = value(edge_now_[out_.shore_edges[e]], edge_later_[out_.shore_edges[e]]);
  const double on_target = valued_target_ ? std::max(0.0, plan_.target_value(t)) : 0.0;
  // In the disc the vehicle has arrived: no time left is needed unless the disc has a value.
  const float target_v = on_target <= 0 ? 0.0f : on_target < cap - kTolerance ? static_cast<float>(on_target) : M;
  for (std::size_t p = 0; p < n_; ++p) dst[p] = in_target_[p] ? target_v : value(now_[p], later_[p]);
}

// After the step from t0 back to t1: the departure at t1 and the en-route times in [t1, t0).
void LayerMarch::publish_if_kept(UtcSeconds t0, UtcSeconds t1) {
  const DepartureWindow& window = plan_.window;
  for (; next_en_route_ >= 0 && out_.en_route_times[next_en_route_] > t1 - 1e-3; --next_en_route_)
    publish_into(window.count + next_en_route_, out_.en_route_times[next_en_route_], t0, t1);
  for (; next_departure_ >= 0 && std::fabs(window.departure(next_departure_) - t1) < 1e-6; --next_departure_)
    publish_into(next_departure_, t1, t0, t1);
}

semi_lagrangian::Step LayerMarch::sampler(int k, const float* values, const float* edge_values) const {
  const UtcSeconds t1 = plan_.times[k], t = plan_.times[k + 1];
  Step s{g_, values, u0_.data(), v0_.data(), uh_.data(), vh_.data(), clearance_now_.data(),
         clearance_now_.data(), near_obstacle_.data(), may_reach_.data(), t1 - t, r_, vmax_, plan_.target,
         disc_zone_m2(g_, plan_.target), 1 / g_.dx_m, 1 / g_.dy_m, cap_at(t), kTolerance, k};
  s.edge_later = edge_values;
  s.top_rate = c_top_;
  s.cost_rate = c_top_;
  s.t = t;
  // The value is read at t itself, not a step later.
  s.dt = 0;
  return s;
}

void LayerMarch::step(int k) {
  const TargetDisc& target = plan_.target;
  const UtcSeconds t1 = plan_.times[k], t = plan_.times[k + 1];
  const double dt = t1 - t;
  const double cell = std::min(g_.dx_m, g_.dy_m);
  flow_.currents_at(t, u0_, v0_);
  flow_.currents_at(t + 0.5 * dt, uh_, vh_);
  flow_.clearances_at(t, clearance_now_);
  const int reach_cells = 2 + static_cast<int>(std::ceil((r_ + vmax_) * dt / cell));
  // Nodes whose step may touch an obstacle: within a step of a node that is in one or
  // whose cell the shoreline may cross.
#pragma omp parallel for num_threads(threads_)
  for (std::size_t p = 0; p < n_; ++p) shore_[p] = clearance_now_[p] < cell;
  dilate_mask(g_, shore_.data(), reach_cells, near_obstacle_, threads_);
  const double later_cap = cap_at(t1);
  const double tolerance = kTolerance;
#pragma omp parallel for num_threads(threads_)
  for (std::size_t p = 0; p < n_; ++p) reachable_[p] = later_[p] < later_cap - tolerance;
  dilate_mask(g_, reachable_.data(), reach_cells, may_reach_, threads_);
  // The disc itself may hold no node (a target smaller than a cell): nodes that can
  // arrive within one step are within reach however coarse the grid.
  const double arrival_reach = (r_ + vmax_) * dt + target.radius_m + std::max(g_.dx_m, g_.dy_m);
  const int i0 = std::max(0, static_cast<int>(std::floor(g_.fi(target.x_m - arrival_reach))));
  const int i1 = std::min(g_.nx - 1, static_cast<int>(std::ceil(g_.fi(target.x_m + arrival_reach))));
  const int j0 = std::max(0, static_cast<int>(std::floor(g_.fj(target.y_m - arrival_reach))));
  const int j1 = std::min(g_.ny - 1, static_cast<int>(std::ceil(g_.fj(target.y_m + arrival_reach))));
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i)
      if (target.distance_to_centre(g_.x(i), g_.y(j)) <= arrival_reach) may_reach_[g_.index(i, j)] = 1;
  if (capped_)
    extend_beyond_reach(g_, later_, reachable_, static_cast<float>(later_cap), static_cast<float>(c_top_ / (r_ + vmax_)),
                        2, threads_);

  Step s{g_, later_.data(), u0_.data(), v0_.data(), uh_.data(), vh_.data(), clearance_now_.data(),
         clearance_later_.data(), near_obstacle_.data(), may_reach_.data(), dt, r_, vmax_, target,
         disc_zone_m2(g_, target), 1 / g_.dx_m, 1 / g_.dy_m, cap_at(t), tolerance, k};
  s.target_value = valued_target_ ? &plan_.target_value : nullptr;
  s.t = t;
  s.edge_later = edge_later_.data();
  s.top_rate = c_top_;
  s.later_cap = later_cap;
  // V's cliff next to the disc: only where the flown approaches run (a current that can sweep
  // the vehicle past the disc), out to twice their reach.
  if (plan_.cliff_cells && approaches_ && approach_.strong_current(t, std::min(t + cap_at(t), t + 7200.0))) {
    const double zone = target.radius_m + 2 * plan_.settings.approach_reach_m;
    s.cliff_zone_m2 = zone * zone;
  }
  const RunningCost& cost = plan_.cost;
  std::vector<Step> by_speed;
  by_speed.reserve(cost.count());
  for (std::size_t c = 0; choosing_speed_ && c < cost.count(); ++c) {
    by_speed.push_back(s);
    by_speed.back().r = cost.speeds_mps[c];
    by_speed.back().cost_rate = cost.rates[c];
  }
  const int speeds = static_cast<int>(cost.count());
#pragma omp parallel for schedule(dynamic, 4) num_threads(threads_)
  for (int j = 0; j < g_.ny; ++j)
    for (int i = 0; i < g_.nx; ++i) {
      const std::size_t p = g_.index(i, j);
      if (in_target_[p]) now_[p] = kInTarget;
      else if (!choosing_speed_) now_[p] = update_node(s, i, j, heading_x_[p], heading_y_[p]);
      else  // every candidate speed every 32nd step, staggered over the grid (bench_energy: every 16th
            // 6 % slower, every 8th 14 %, E the same within 0.001 % on average, 0.6 % at most)
        now_[p] = update_node_choosing_speed(by_speed.data(), speeds, i, j, heading_x_[p], heading_y_[p],
                                             node_speed_[p], (k + i + j) % 32 == 0);
    }
  // Shore points: only edges with an end within a cell of the shore can cross it.
#pragma omp parallel for schedule(dynamic, 256) num_threads(threads_)
  for (std::size_t e = 0; e < edges_; ++e) {
    std::size_t a, b;
    edge_nodes(g_, e, a, b);
    if (!(shore_[a] || shore_[b])) edge_now_[e] = kInvalid;
    else if (!choosing_speed_) edge_now_[e] = update_shore_point(s, e);
    else edge_now_[e] = update_shore_point_choosing_speed(by_speed.data(), speeds, e, edge_speed_[e], (k + e) % 8 == 0);
  }
  const SolverSettings& settings = plan_.settings;
  if (approaches_ && (is_departure(t) || last_approach_ - t >= settings.approach_every_s - 1e-6) &&
      approach_.strong_current(t, std::min(t + cap_at(t), t + 7200.0))) {
    last_approach_ = t;
    const DepartureWindow& window = plan_.window;
    // The departure layers already marched within half an hour after t.
    std::vector<LaterLayer> later_layers;
    for (int d = next_departure_ + 1; d < window.count && window.departure(d) <= t + 1800; ++d)
      if (window.departure(d) > t + 1e-6)
        later_layers.push_back({window.departure(d), out_.layer(d), static_cast<float>(plan_.unreachable)});
    const long slot = std::lround((window.horizon_end - t) / settings.approach_every_s);
    fly_approaches(approach_, t, cap_at(t) - tolerance, slot, later_layers, clearance_now_, heading_x_, heading_y_,
                   approach_laws_, now_, threads_);
  }
}

void LayerMarch::finish(int k) {
  std::swap(now_, later_);
  std::swap(edge_now_, edge_later_);
  std::swap(clearance_now_, clearance_later_);
  publish_if_kept(plan_.times[k], plan_.times[k + 1]);
}

ValueFunction LayerMarch::take() {
  if (next_en_route_ >= 0) throw std::logic_error("an en-route time is missing from the solver's schedule");
  return std::move(out_);
}

}  // namespace tideplan
