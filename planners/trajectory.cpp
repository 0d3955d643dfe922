#include "planners/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/plane_length.hpp"
#include "core/solver/value_solver.hpp"
#include "planners/lookahead_path.hpp"
#include "planners/path_polish.hpp"

namespace tideplan {

namespace {

constexpr int kFallbackHeadings = 48;
constexpr double kFallbackLookahead = 4;  // steps

struct State {
  double x, y;
};

struct Integrator {
  const ValueSampler& value;
  const CurrentSampler& current;
  const TargetDisc& target;
  double r;

  // Velocity over ground and the heading used; false where V gives no direction.
  bool velocity(UtcSeconds t, double x, double y, double& vx, double& vy, double& ex, double& ey) const {
    double u, v;
    return current.current(t, x, y, u, v) && velocity(t, x, y, u, v, vx, vy, ex, ey);
  }
  // The same where the current (u, v) there is known.
  bool velocity(UtcSeconds t, double x, double y, double u, double v, double& vx, double& vy, double& ex,
                double& ey) const {
    if (!value.descent(t, x, y, ex, ey)) return false;
    vx = u + r * ex;
    vy = v + r * ey;
    return true;
  }

  // The solver's step, where the feedback law's step would cross land: the heading whose clear
  // leg leads to the least V, judged four steps ahead (that leg clear too, its end placed by a
  // midpoint step in the current) and flown for one. Judged one step ahead, along a bank V's
  // differences over half a cell were mostly the interpolation's, and slow paths crept along
  // the shore. Sado, 0.7 m/s, paths from every fifth node within 1 % of V: 87 % one step ahead,
  // 96.2 % three (straight in the start's current), 97.1 % four, 97.7 % six, 97.9 % eight; but
  // the depth paths, whose deeper layers have more land, fell from 93 % (three) to 91 % (six)
  // and 88 % (eight): docs/planners.md. Where no heading clears four steps, one.
  // here: the clearance at (t, x, y) (NaN: not known).
  bool dynamic_programming_step(UtcSeconds t, double dt, double x, double y, double u, double v, double here,
                                State& next, double& ex, double& ey) const {
    if (std::isnan(here)) here = current.clearance(t, x, y);
    for (const double ahead : {kFallbackLookahead * dt, dt}) {
      double best = INFINITY;
      for (int k = 0; k < kFallbackHeadings; ++k) {
        const double a = 2 * std::numbers::pi * k / kFallbackHeadings;
        const double hx = std::cos(a), hy = std::sin(a);
        const double xf = x + dt * (u + r * hx), yf = y + dt * (v + r * hy);
        if (!path_leg_clear(current, t, t + dt, x, y, xf, yf, here)) continue;
        double xa = xf, ya = yf;
        if (ahead > dt) {  // by a midpoint step (straight in the start's current: 96.8 % above, not 97.1 %)
          double um, vm;
          const double xs = x + ahead * (u + r * hx), ys = y + ahead * (v + r * hy);
          if (!current.current(t + 0.5 * ahead, 0.5 * (x + xs), 0.5 * (y + ys), um, vm)) continue;
          xa = x + ahead * (um + r * hx), ya = y + ahead * (vm + r * hy);
          if (!path_leg_clear(current, t, t + ahead, x, y, xa, ya, here)) continue;
        }
        const auto later = value.value_near_front(t + ahead, xa, ya);
        if (later && *later < best) best = *later, next = {xf, yf}, ex = hx, ey = hy;
      }
      if (best < INFINITY) return true;
    }
    return false;
  }
};

// A path's handovers to later layers (with_final_approach): each is a short flight, then a path
// from its end; where V near the disc came from a chain of them, the path follows the chain.
constexpr int kHandovers = 4;
// The solver's approaches hand over to the departure layers within half an hour
// (core/solver/layer_march.cpp); a path's may, to any kept layer then.
constexpr double kHandoverWithin_s = 1800;
// A path later than V by more than this share tries the look-ahead path too: on the Sado job,
// of the paths from every fifth node, 1.9 % at 1.0 m/s and 11.2 % at 0.7 m/s (2026-12-22).
constexpr double kLookaheadWhenLate = 0.005;

Trajectory feedback_trajectory(const ValueSampler& value, const CurrentSampler& current, const TargetDisc& target,
                               UtcSeconds t0, double x0, double y0, const TrajectoryOptions& options,
                               FinalApproachStart& approach, bool hand_over);

}  // namespace

bool path_leg_clear(const CurrentSampler& current, UtcSeconds t0, UtcSeconds t1, double x, double y, double xf,
                    double yf, double start, double* end) {
  if (std::isnan(start)) start = current.clearance(t0, x, y);
  if (!(start > 0)) {
    const double c = current.clearance(t1, xf, yf);
    if (end) *end = c;
    return c > 0;
  }
  return current.leg_is_clear(t0, t1, x, y, xf, yf, start, end);  // the start not sampled twice
}

FinalApproachStart try_final_approach(const TargetApproach& approach, UtcSeconds t, double x, double y, double budget,
                                      std::size_t points, double path_length_m, const std::vector<LaterLayer>& later) {
  ApproachLaw law, into_disc;
  double into_disc_cost = 0;
  const double c = approach.best_cost(t, x, y, budget, budget, {}, true, &law, later, &into_disc, &into_disc_cost);
  if (!law.known || !(c < budget)) return {};
  return {true, t, x, y, c, path_length_m, points, law, into_disc, into_disc_cost};
}

ApproachFlight fly_final_approach(const TargetApproach& approach, const FinalApproachStart& a, Trajectory& tr,
                                  bool record_points, ApproachPoint* end) {
  std::vector<ApproachPoint> flown;
  // A handover's cost counts the later layer's V, which the flight to it need not beat.
  const double limit = a.law.hands_over ? INFINITY : a.cost + 1;
  bool handed_over = false;
  if (!approach.path_of(a.t, a.x, a.y, a.law, limit, flown, &handed_over) || flown.size() < 2)
    return ApproachFlight::failed;
  if (record_points) tr.points.resize(a.points);
  tr.path_length_m = a.path_length_m;
  for (std::size_t k = 0; k < flown.size(); ++k) {
    const ApproachPoint& q = flown[k];
    if (k > 0) tr.path_length_m += length(q.x - flown[k - 1].x, q.y - flown[k - 1].y);
    const ApproachPoint& next = flown[std::min(k + 1, flown.size() - 1)];
    const ApproachPoint& prev = k + 1 < flown.size() ? q : flown[k - 1];
    const double sog = next.t > prev.t ? length(next.x - prev.x, next.y - prev.y) / (next.t - prev.t) : 0;
    if (record_points) tr.points.push_back({q.t, q.x, q.y, compass_heading_deg(q.ex, q.ey), sog, tr.path_length_m});
  }
  tr.arrival = flown.back().t;
  tr.status = handed_over ? TrajectoryStatus::lost : TrajectoryStatus::reached;
  if (end) *end = flown.back();
  return handed_over ? ApproachFlight::handed_over : ApproachFlight::reached;
}

namespace {

// The path's final approach where it beats the feedback law's own way in. A law that hands
// over to a later layer (as the solver's did, where V came from one) is flown to it and the
// path goes on from there, handing over at most `handovers` more times; then the best law into
// the disc is flown too, as the handover's estimate (the later layer's V) may promise more than
// its path keeps. Of these and the feedback law's path the quickest is kept, by arrival.
Trajectory with_final_approach(const ValueSampler& value, const CurrentSampler& current, const TargetDisc& target,
                               UtcSeconds t0, double x0, double y0, const TrajectoryOptions& options, int handovers) {
  FinalApproachStart approach;
  Trajectory best = feedback_trajectory(value, current, target, t0, x0, y0, options, approach, handovers > 0);
  if (!approach.found || (best.status == TrajectoryStatus::reached && best.arrival - approach.t <= approach.cost))
    return best;
  const Trajectory feedback = best;
  auto keep = [&](Trajectory&& path) {
    if (path.status == TrajectoryStatus::reached && (best.status != TrajectoryStatus::reached || path.arrival < best.arrival))
      best = std::move(path);
  };
  const TargetApproach& laws = *options.final_approach;
  FinalApproachStart into_disc = approach;
  if (approach.law.hands_over) {
    Trajectory handed = feedback;
    ApproachPoint end{};
    const ApproachFlight flight = fly_final_approach(laws, approach, handed, options.record_points, &end);
    if (flight == ApproachFlight::handed_over) {
      const Trajectory rest = with_final_approach(value, current, target, end.t, end.x, end.y, options, handovers - 1);
      if (rest.status == TrajectoryStatus::reached) {
        // The handover point is the rest's first; its distances count on from the flight's.
        const std::size_t from = handed.points.size();
        handed.points.insert(handed.points.end(), rest.points.begin() + std::min<std::size_t>(1, rest.points.size()),
                             rest.points.end());
        for (std::size_t k = from; k < handed.points.size(); ++k) handed.points[k].path_length_m += handed.path_length_m;
        handed.path_length_m += rest.path_length_m;
        handed.arrival = rest.arrival;
        handed.status = TrajectoryStatus::reached;
      }
    }
    keep(std::move(handed));
    into_disc.found = approach.into_disc.known;
    into_disc.law = approach.into_disc, into_disc.cost = approach.into_disc_cost;
  }
  if (into_disc.found) {
    Trajectory flown = feedback;
    fly_final_approach(laws, into_disc, flown, options.record_points);
    keep(std::move(flown));
  }
  return best;
}

}  // namespace

Trajectory optimal_trajectory(const ValueSampler& value, const CurrentSampler& current,
                              const TargetDisc& target, UtcSeconds t0, double x0, double y0,
                              const TrajectoryOptions& options) {
  Trajectory tr = with_final_approach(value, current, target, t0, x0, y0, options, kHandovers);
  // Where it misses V, the look-ahead paths too (planners/lookahead_path.hpp), the quickest kept.
  // Only for a path of V's own vehicle flown whole: the look-ahead prices seconds.
  const ValueFunction& vf = value.value_function();
  const bool own_vehicle = options.speed_mps <= 0 || same_speed(options.speed_mps, vf.speed_mps);
  if (!options.lookahead || vf.chooses_speed() || !own_vehicle || options.max_duration_s > 0) return tr;
  if (tr.status == TrajectoryStatus::unreachable) return tr;
  const double limit_s = 1.5 * tr.expected_time_s + 3600;
  const RunningCost time_cost = RunningCost::minimum_time(vf.speed_mps);
  LookaheadOptions lo;
  lo.step_length_m = options.step_length_m;
  lo.record_points = options.record_points;
  for (const double seconds : kLookaheadHorizons_s) {
    if (tr.status == TrajectoryStatus::reached && tr.travel_time_s() <= (1 + kLookaheadWhenLate) * tr.expected_time_s)
      break;
    lo.lookahead_s = seconds;
    Trajectory ahead = lookahead_path(value, current, target, t0, x0, y0, time_cost, limit_s, lo);
    if (ahead.status == TrajectoryStatus::reached && (tr.status != TrajectoryStatus::reached || ahead.arrival < tr.arrival))
      tr = std::move(ahead);
  }
  // Still late: the quickest polished (planners/path_polish.hpp). The polish starts from the
  // path's points; where they were not asked for, the path is flown again with them: for these
  // few paths, instead of every path recording its points.
  if (!options.polish || tr.status != TrajectoryStatus::reached ||
      tr.travel_time_s() <= (1 + kLookaheadWhenLate) * tr.expected_time_s)
    return tr;
  if (!options.record_points) {
    TrajectoryOptions with_points = options;
    with_points.record_points = true;
    Trajectory polished = optimal_trajectory(value, current, target, t0, x0, y0, with_points);
    polished.points = {};
    return polished;
  }
  PolishOptions po;
  po.step_length_m = options.step_length_m;
  return polish_path(tr, current, target, time_cost, std::numeric_limits<double>::infinity(), po);
}

namespace {

// The kept layers after t and within kHandoverWithin_s of it, for a law to hand over to (the
// sampler holds them in order of time).
std::vector<LaterLayer> layers_after(const ValueSampler& value, UtcSeconds t) {
  const std::vector<UtcSeconds>& times = value.kept_times();
  const auto unreachable = static_cast<float>(0.5 * value.value_function().unreachable_s);
  std::vector<LaterLayer> later;
  for (std::size_t k = std::upper_bound(times.begin(), times.end(), t + 1e-6) - times.begin();
       k < times.size() && times[k] <= t + kHandoverWithin_s; ++k)
    later.push_back({times[k], value.kept_layers()[k], unreachable});
  return later;
}

Trajectory feedback_trajectory(const ValueSampler& value, const CurrentSampler& current, const TargetDisc& target,
                               UtcSeconds t0, double x0, double y0, const TrajectoryOptions& options,
                               FinalApproachStart& approach, bool hand_over) {
  Trajectory tr;
  tr.departure = t0;
  const ValueFunction& vf = value.value_function();
  const double r = options.speed_mps > 0 ? options.speed_mps : vf.speed_mps;
  const double L = options.step_length_m > 0 ? options.step_length_m
                                             : 0.5 * std::min(vf.grid.dx_m, vf.grid.dy_m);
  auto record = [&](UtcSeconds t, double x, double y, double ex, double ey, double sog) {
    if (options.record_points) tr.points.push_back({t, x, y, compass_heading_deg(ex, ey), sog, tr.path_length_m});
  };

  if (target.contains(x0, y0)) {
    tr.status = TrajectoryStatus::reached;
    tr.arrival = t0;
    tr.expected_time_s = 0;
    record(t0, x0, y0, 0, 1, 0);
    return tr;
  }
  // Near the front where the horizon (or a later stage's deadline) cuts reachability off
  // between two departure layers, the layer that reaches lends its value, as along the path.
  const auto V0 = value.value_near_front(t0, x0, y0);
  if (!V0) return tr;  // unreachable: no path
  tr.expected_time_s = *V0;
  tr.status = TrajectoryStatus::lost;
  const UtcSeconds t_limit = options.max_duration_s > 0 ? std::min(t0 + options.max_duration_s, t0 + 1.5 * *V0 + 3600.0)
                                                        : t0 + 1.5 * *V0 + 3600.0;

  const Integrator in{value, current, target, r};
  double x = x0, y = y0;
  UtcSeconds t = t0;
  // The clearance at (t, x, y): the end of the last step's leg check, so that each step samples
  // its start once (NaN: not known).
  double here = std::numeric_limits<double>::quiet_NaN();
  bool first = true;
  bool approach_tried = !options.final_approach;
  while (t < t_limit) {
    double u, v;
    if (!current.current(t, x, y, u, v)) return tr;
    const double dt = L / (r + length(u, v));

    const double dcx = target.x_m - x, dcy = target.y_m - y;
    // First within the approach's reach: the best flown approach from here, to compare with
    // the feedback law's own way in when the path is done (optimal_trajectory).
    if (!approach_tried && length(dcx, dcy) - target.radius_m <= options.final_approach->reach_m()) {
      approach_tried = true;
      // The flown path starts with this state, the last point recorded (if any).
      approach = try_final_approach(*options.final_approach, t, x, y, t_limit - t,
                                    tr.points.empty() ? std::size_t{0} : tr.points.size() - 1, tr.path_length_m,
                                    hand_over && !vf.chooses_speed() ? layers_after(value, t) : std::vector<LaterLayer>{});
    }
    // Reaching the disc within this step: exact for the local current, as in the solver.
    const double T = arrival_time_uniform(dcx, dcy, u, v, r, target.radius_m);
    if (T <= dt) {
      const double ax = x + u * T, ay = y + v * T;
      const double toward = length(target.x_m - ax, target.y_m - ay);
      double ex = toward > 0 ? (target.x_m - ax) / toward : 1, ey = toward > 0 ? (target.y_m - ay) / toward : 0;
      const double xf = ax + r * T * ex, yf = ay + r * T * ey;
      if (current.leg_is_clear(t, t + T, x, y, xf, yf, here)) {
        if (first) record(t, x, y, ex, ey, length(u + r * ex, v + r * ey));
        tr.path_length_m += length(xf - x, yf - y);
        tr.arrival = t + T;
        tr.status = TrajectoryStatus::reached;
        record(t + T, xf, yf, ex, ey, length(u + r * ex, v + r * ey));
        return tr;
      }
    }

    double k1x, k1y, k2x, k2y, k3x, k3y, k4x, k4y, ex, ey, ux, uy;
    State next{};
    bool ok = in.velocity(t, x, y, u, v, k1x, k1y, ex, ey) &&
              in.velocity(t + 0.5 * dt, x + 0.5 * dt * k1x, y + 0.5 * dt * k1y, k2x, k2y, ux, uy);
    if (ok && options.midpoint) {
      next = {x + dt * k2x, y + dt * k2y};
    } else if (ok) {
      ok = in.velocity(t + 0.5 * dt, x + 0.5 * dt * k2x, y + 0.5 * dt * k2y, k3x, k3y, ux, uy) &&
           in.velocity(t + dt, x + dt * k3x, y + dt * k3y, k4x, k4y, ux, uy);
      if (ok) next = {x + dt / 6 * (k1x + 2 * k2x + 2 * k3x + k4x), y + dt / 6 * (k1y + 2 * k2y + 2 * k3y + k4y)};
    }
    double there = std::numeric_limits<double>::quiet_NaN();
    if (ok) ok = path_leg_clear(current, t, t + dt, x, y, next.x, next.y, here, &there);
    if (!ok && !in.dynamic_programming_step(t, dt, x, y, u, v, here, next, ex, ey)) return tr;
    if (first) record(t, x, y, ex, ey, length(u + r * ex, v + r * ey));
    first = false;

    // Crossing into the disc during the step: where the segment meets the circle.
    const double sx = next.x - x, sy = next.y - y, seg = length(sx, sy);
    if (target.contains(next.x, next.y)) {
      const double f = target.entry_fraction(x, y, sx, sy);
      tr.path_length_m += f * seg;
      tr.arrival = t + f * dt;
      tr.status = TrajectoryStatus::reached;
      record(tr.arrival, x + f * sx, y + f * sy, ex, ey, seg / dt);
      return tr;
    }
    tr.path_length_m += seg;
    t += dt;
    x = next.x;
    y = next.y;
    here = ok ? there : std::numeric_limits<double>::quiet_NaN();
    if (options.record_points) {
      double u1, v1, e1x, e1y;
      if (current.current(t, x, y, u1, v1) && value.descent(t, x, y, e1x, e1y))
        record(t, x, y, e1x, e1y, length(u1 + r * e1x, v1 + r * e1y));
      else
        record(t, x, y, ex, ey, seg / dt);
    }
  }
  return tr;
}

}  // namespace
}  // namespace tideplan
