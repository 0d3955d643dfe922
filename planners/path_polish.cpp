#include "planners/path_polish.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "core/plane_length.hpp"
#include "core/running_cost.hpp"
#include "planners/midpoint_step.hpp"
#include "planners/trajectory.hpp"

namespace tideplan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kRadPerDeg = std::numbers::pi / 180;
// A try is kept when it costs this much less (s or J): less would chase round-off.
constexpr double kLeastGain = 1e-3;

// Where the vehicle is at a knot, and what it has flown to get there.
struct KnotState {
  UtcSeconds t = 0;
  double x = 0, y = 0, length_m = 0;
  double used = 0;  // the cost so far (for minimum time, the time)
  double clearance = std::numeric_limits<double>::quiet_NaN();  // at (t, x, y); NaN: not known
};

// A heading schedule: the seed's heading (its points', each held to the next) turned by offsets
// (degrees) at the knots, linear between them, the last held after it; the speed through the
// water the seed's at each time (of a vehicle choosing its speed: moving it too, a step of the
// cost's speeds between two knots, bettered none of the sado-energy paths that miss E) or the
// cost's only one. The knots are points of the seed, so that a try flies on from where the seed
// was (or an earlier try took it): an open loop replay of a whole path drifts aground along a
// bank.
class Flier {
 public:
  Flier(const CurrentSampler& current, const TargetDisc& target, const Trajectory& seed, const RunningCost& cost,
        std::vector<UtcSeconds> knot_times, double step_m, UtcSeconds deadline)
      : current_(current), target_(target), seed_(seed.points), cost_(cost), knots_(std::move(knot_times)),
        step_m_(step_m), deadline_(deadline), priced_(!cost.is_minimum_time()) {
    for (const TrajectoryPoint& p : seed_) speed_.push_back(speed_index(cost, p));
  }

  // Flies `turn` from knot m (states[m] its state) until it enters the disc (the cost then) or
  // its cost reaches `limit`, storing the state at each later knot in `states` and the last
  // knot passed in `passed`; each point flown into `points` where given. +inf where it runs
  // aground, leaves the forecast or is late for the deadline.
  double fly(const std::vector<double>& turn, std::size_t m, std::vector<KnotState>& states, double limit,
             std::size_t& passed, std::vector<TrajectoryPoint>* points = nullptr) const {
    KnotState s = states[m];
    std::size_t k = m;
    const std::size_t last = knots_.size() - 1;
    // The seed's point at or before the step's start: time only moves on, so a cursor, not a
    // search per step; the midpoint's from it.
    std::size_t at = seed_at(s.t);
    while (s.used < limit && s.t <= deadline_) {
      double u, v, xf, yf;
      if (!current_.current(s.t, s.x, s.y, u, v)) return kInf;
      const UtcSeconds next_knot = k < last ? knots_[k + 1] : kInf;
      at = seed_from(at, s.t);
      const std::size_t speed = speed_[at];
      const double r = cost_.speeds_mps[speed], rate = cost_.rates[speed];
      const double dt = std::min(step_m_ / (r + length(u, v)), next_knot - s.t);
      const double tm = s.t + 0.5 * dt;
      const double w = k < last ? std::clamp((tm - knots_[k]) / (knots_[k + 1] - knots_[k]), 0.0, 1.0) : 0.0;
      const double deg =
          seed_[seed_from(at, tm)].heading_deg + (k < last ? (1 - w) * turn[k] + w * turn[k + 1] : turn[last]);
      const double ex = std::sin(deg * kRadPerDeg), ey = std::cos(deg * kRadPerDeg);
      if (!midpoint_step(current_, s.t, s.x, s.y, u, v, r, ex, ey, dt, xf, yf)) return kInf;
      double there;
      if (!path_leg_clear(current_, s.t, s.t + dt, s.x, s.y, xf, yf, s.clearance, &there)) return kInf;
      const double sx = xf - s.x, sy = yf - s.y, seg = length(sx, sy);
      auto record = [&](UtcSeconds t, double x, double y, double length_m, double used) {
        if (!points) return;
        points->push_back({t, x, y, compass_heading_deg(ex, ey), seg / dt, length_m});
        if (priced_) points->back().speed_through_water_mps = r, points->back().energy_used_j = used;
      };
      record(s.t, s.x, s.y, s.length_m, s.used);
      if (target_.meets(s.x, s.y, sx, sy)) {
        const double f = target_.entry_fraction(s.x, s.y, sx, sy);
        if (s.t + f * dt > deadline_) return kInf;
        record(s.t + f * dt, s.x + f * sx, s.y + f * sy, s.length_m + f * seg, s.used + rate * f * dt);
        return s.used + rate * f * dt;
      }
      s = {s.t + dt, xf, yf, s.length_m + seg, s.used + rate * dt, there};
      if (s.t >= next_knot - kStepTimeSlack_s) {
        s.t = next_knot;
        states[++k] = s;
        passed = k;
      }
    }
    return kInf;
  }

 private:
  // The index of the seed's point at or before t (its first before it).
  std::size_t seed_at(UtcSeconds t) const {
    const auto after = std::upper_bound(seed_.begin(), seed_.end(), t,
                                        [](UtcSeconds a, const TrajectoryPoint& p) { return a < p.time; });
    return after == seed_.begin() ? 0 : static_cast<std::size_t>(after - seed_.begin()) - 1;
  }
  // The same, from the point `at` (at or before t) on.
  std::size_t seed_from(std::size_t at, UtcSeconds t) const {
    while (at + 1 < seed_.size() && seed_[at + 1].time <= t) ++at;
    return at;
  }
  // The cost's speed nearest the point's (the top one where the point has none).
  static std::size_t speed_index(const RunningCost& cost, const TrajectoryPoint& p) {
    if (cost.is_minimum_time() || !std::isfinite(p.speed_through_water_mps)) return cost.count() - 1;
    std::size_t best = 0;
    for (std::size_t i = 1; i < cost.count(); ++i)
      if (std::fabs(cost.speeds_mps[i] - p.speed_through_water_mps) <
          std::fabs(cost.speeds_mps[best] - p.speed_through_water_mps))
        best = i;
    return best;
  }
  const CurrentSampler& current_;
  const TargetDisc& target_;
  const std::vector<TrajectoryPoint>& seed_;
  const RunningCost& cost_;
  std::vector<std::size_t> speed_;  // per seed point: its speed among the cost's, found once
  std::vector<UtcSeconds> knots_;
  double step_m_;
  UtcSeconds deadline_;
  bool priced_;
};

}  // namespace

Trajectory polish_path(const Trajectory& seed, const CurrentSampler& current, const TargetDisc& target,
                       const RunningCost& cost, UtcSeconds deadline, const PolishOptions& options) {
  if (seed.status != TrajectoryStatus::reached || seed.points.size() < 3 || !(seed.travel_time_s() > 0)) return seed;
  const PlaneGrid& g = current.flow().grid;
  const double step_m = options.step_length_m > 0 ? options.step_length_m : 0.5 * std::min(g.dx_m, g.dy_m);
  const double h = std::max(options.min_knot_s, seed.travel_time_s() / std::max(1, options.max_knots - 1));
  // The knots: the seed's points at least h apart, the disc's entry (its last point) not one.
  std::vector<std::size_t> at_point{0};
  for (std::size_t p = 1; p + 1 < seed.points.size(); ++p)
    if (seed.points[p].time >= seed.points[at_point.back()].time + h) at_point.push_back(p);
  const bool priced = !cost.is_minimum_time();
  // The cost so far at a point of the seed, and the seed's to the disc.
  auto used_at = [&](const TrajectoryPoint& q) { return priced ? q.energy_used_j : q.time - seed.departure; };
  const double seed_cost = used_at(seed.points.back());
  if (!std::isfinite(seed_cost)) return seed;
  std::vector<UtcSeconds> knot_times;
  std::vector<KnotState> states;
  for (std::size_t p : at_point) {
    const TrajectoryPoint& q = seed.points[p];
    knot_times.push_back(q.time);
    states.push_back({q.time, q.x_m, q.y_m, q.path_length_m, used_at(q)});
  }
  const std::size_t knots = knot_times.size();
  const Flier flier(current, target, seed, cost, knot_times, step_m, deadline);

  // Each try is cut at the best cost so far: only a cheaper path is of use. `anchor`: the first
  // knot a kept try changed the path from (the seed's points before it are kept).
  std::vector<double> turn(knots);  // zeros: the seed
  std::vector<KnotState> trial_states(knots);
  double best = seed_cost;
  std::size_t best_passed = knots - 1;  // the last knot before the best path enters the disc
  std::size_t anchor = knots;
  for (double step = options.first_step_deg; step >= options.last_step_deg - 1e-9; step *= 0.5)
    for (int sweep = 0; sweep < options.sweeps; ++sweep) {
      bool moved = false;
      // Three moves at each knot k, each changing the path from knot k - 1 on, so that a try
      // flies from there: kind 0 turns knot k alone (a bend), 1 turns it and every knot after
      // it (the rest swung round), 2 turns k one way and k + 1 the other (the path shifted
      // sideways there). With bends alone the search stalls where a turn early on needs the
      // rest to follow: tests/test_path_polish.cpp's dog-leg ended 6.0 % above the least time
      // (bends and swings 1.8 %, all three 1.0 %), its way round the island 2.6 % (2.5 %, 1.7 %).
      // A move that helps is made again until it no longer does.
      for (std::size_t k = 0; k < knots; ++k) {
        const std::size_t from = k > 0 ? k - 1 : 0;
        if (from > best_passed) break;
        auto apply = [&](int kind, double t) {
          if (kind == 1)
            for (std::size_t m = k; m < knots; ++m) turn[m] += t;
          else
            turn[k] += t;
          if (kind == 2 && k + 1 < knots) turn[k + 1] -= t;
        };
        auto try_move = [&](int kind, double t) {
          bool helped = false;
          for (;;) {
            apply(kind, t);
            std::copy(states.begin(), states.begin() + static_cast<long>(from) + 1, trial_states.begin());
            std::size_t passed = from;
            const double a = flier.fly(turn, from, trial_states, best, passed);
            if (!(a < best - kLeastGain)) break;
            best = a, best_passed = passed, helped = true;
            anchor = std::min(anchor, from);
            states.swap(trial_states);
          }
          apply(kind, -t);
          return helped;
        };
        for (const int kind : {0, 1, 2})
          if (try_move(kind, step) || try_move(kind, -step)) {
            moved = true;
            break;
          }
      }
      if (!moved) break;
    }
  if (anchor == knots) return seed;
  Trajectory out;
  out.departure = seed.departure;
  out.expected_time_s = seed.expected_time_s;
  out.points.assign(seed.points.begin(), seed.points.begin() + static_cast<long>(at_point[anchor]));
  std::size_t passed = anchor;
  if (!(flier.fly(turn, anchor, states, kInf, passed, &out.points) < seed_cost)) return seed;
  out.arrival = out.points.back().time;
  out.status = TrajectoryStatus::reached;
  out.path_length_m = out.points.back().path_length_m;
  return out;
}

}  // namespace tideplan
