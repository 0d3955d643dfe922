#include "planners/lookahead_path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/plane_length.hpp"
#include "planners/midpoint_step.hpp"
#include "planners/trajectory.hpp"

namespace tideplan {
namespace {

struct Leg {
  bool flown = false;   // false: aground, off the grid
  bool reached = false;  // into the disc at (t, x, y)
  UtcSeconds t = 0;
  double x = 0, y = 0, length_m = 0;
};

// A heading (hx, hy) held from (t, x, y) for `duration` s by midpoint steps of at most `step_m`
// over ground, each leg clear of land when flown (path_leg_clear), ending early in the disc.
// `visit(t, x, y, sog, length)`: each step's start, its speed over ground and the distance
// flown before it, for the path's points.
template <class Visit>
Leg hold_heading(const CurrentSampler& current, const TargetDisc& target, double r, UtcSeconds t, double x,
                 double y, double hx, double hy, double duration, double step_m, Visit visit) {
  Leg leg{true, false, t, x, y, 0};
  const UtcSeconds end = t + duration;
  double here = std::numeric_limits<double>::quiet_NaN();
  while (leg.t < end - kStepTimeSlack_s) {
    double u, v, xf, yf;
    if (!current.current(leg.t, leg.x, leg.y, u, v)) return {};
    const double dt = std::min(step_m / (r + length(u, v)), end - leg.t);
    if (!midpoint_step(current, leg.t, leg.x, leg.y, u, v, r, hx, hy, dt, xf, yf)) return {};
    double there;
    if (!path_leg_clear(current, leg.t, leg.t + dt, leg.x, leg.y, xf, yf, here, &there)) return {};
    const double sx = xf - leg.x, sy = yf - leg.y, seg = length(sx, sy);
    if (target.meets(leg.x, leg.y, sx, sy)) {  // where the step crosses the circle
      const double f = target.entry_fraction(leg.x, leg.y, sx, sy);
      visit(leg.t, leg.x, leg.y, seg / dt, leg.length_m);
      return {true, true, leg.t + f * dt, leg.x + f * sx, leg.y + f * sy, leg.length_m + f * seg};
    }
    visit(leg.t, leg.x, leg.y, seg / dt, leg.length_m);
    leg = {true, false, leg.t + dt, xf, yf, leg.length_m + seg};
    here = there;
  }
  return leg;
}

}  // namespace

Trajectory lookahead_path(const ValueSampler& value, const CurrentSampler& current, const TargetDisc& target,
                          UtcSeconds t0, double x0, double y0, const RunningCost& cost, double limit_s,
                          const LookaheadOptions& options) {
  Trajectory tr;
  tr.departure = t0;
  const ValueFunction& vf = value.value_function();
  const double step_m = options.step_length_m > 0 ? options.step_length_m : 0.5 * std::min(vf.grid.dx_m, vf.grid.dy_m);
  const bool priced = !cost.is_minimum_time();  // points carry speed and cost
  // A decision flies at least a second and looks at least as far ahead as it flies.
  const double redecide_s = std::max(options.redecide_s, 1.0), lookahead_s = std::max(options.lookahead_s, redecide_s);
  const auto V0 = value.value_near_front(t0, x0, y0);
  if (!V0) return tr;
  tr.expected_time_s = *V0;
  tr.status = TrajectoryStatus::lost;
  auto ignore = [](UtcSeconds, double, double, double, double) {};
  UtcSeconds t = t0;
  double x = x0, y = y0, used = 0;
  while (t < t0 + limit_s) {
    // The best heading and speed over the look-ahead, or over half of it where no leg that
    // long is clear (along a bank), down to half the re-decision interval.
    double best = INFINITY, bx = 1, by = 0, redecide = redecide_s;
    std::size_t bs = 0;
    for (double ahead = lookahead_s; !(best < INFINITY) && ahead >= 0.5 * redecide_s; ahead *= 0.5) {
      redecide = std::min(redecide_s, ahead);
      for (std::size_t s = 0; s < cost.count(); ++s)
        for (int k = 0; k < options.headings; ++k) {
          const double a = 2 * std::numbers::pi * k / options.headings, hx = std::cos(a), hy = std::sin(a);
          const Leg leg = hold_heading(current, target, cost.speeds_mps[s], t, x, y, hx, hy, ahead, step_m, ignore);
          if (!leg.flown) continue;
          double c = cost.rates[s] * (leg.t - t);
          if (!leg.reached) {
            const auto later = value.value_near_front(leg.t, leg.x, leg.y);
            if (!later) continue;
            c += *later;
          }
          if (c < best) best = c, bx = hx, by = hy, bs = s;
        }
    }
    if (!(best < INFINITY)) return tr;
    const double heading = compass_heading_deg(bx, by), speed = cost.speeds_mps[bs], rate = cost.rates[bs];
    const double travelled = tr.path_length_m, used_before = used;
    const UtcSeconds start = t;
    auto record = [&](UtcSeconds tp, double xp, double yp, double sog, double s) {
      if (!options.record_points) return;
      tr.points.push_back({tp, xp, yp, heading, sog, travelled + s});
      if (priced) tr.points.back().speed_through_water_mps = speed, tr.points.back().energy_used_j = used_before + rate * (tp - start);
    };
    const Leg leg = hold_heading(current, target, speed, t, x, y, bx, by, redecide, step_m, record);
    if (!leg.flown) return tr;
    tr.path_length_m += leg.length_m;
    used += rate * (leg.t - start);
    t = leg.t, x = leg.x, y = leg.y;
    if (leg.reached) {
      if (options.record_points) {
        const double sog = tr.points.back().speed_over_ground_mps;
        record(t, x, y, sog, leg.length_m);
      }
      tr.arrival = t;
      tr.status = TrajectoryStatus::reached;
      return tr;
    }
  }
  return tr;
}

}  // namespace tideplan
