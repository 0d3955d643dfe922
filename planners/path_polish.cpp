#include "planners/path_polish.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "core/plane_length.hpp"
#include "planners/trajectory.hpp"

namespace tideplan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kRadPerDeg = std::numbers::pi / 180;
// A step's end within this of a knot is at the knot: at epoch seconds (~1.5e9 s) a double
// resolves 2.4e-7 s (as planners/lookahead_path.cpp).
constexpr double kTimeSlack_s = 1e-3;

// Where the vehicle is at a knot, and what it has flown to get there.
struct KnotState {
  UtcSeconds t = 0;
  double x = 0, y = 0, length_m = 0;
  double clearance = std::numeric_limits<double>::quiet_NaN();  // at (t, x, y); NaN: not known
};

// A heading schedule: the seed's heading (its points', each held to the next) turned by offsets
// (degrees) at the knots, linear between them, the last held after it. The knots are points of
// the seed, so that a try flies on from where the seed was (or an earlier try took it): an open
// loop replay of a whole path drifts aground along a bank.
class Flier {
 public:
  Flier(const CurrentSampler& current, const TargetDisc& target, const Trajectory& seed,
        std::vector<UtcSeconds> knot_times, double r, double step_m)
      : current_(current), target_(target), seed_(seed.points), knots_(std::move(knot_times)), r_(r), step_m_(step_m) {}

  // Flies `turn` from knot m (states[m] its state) until it enters the disc (its time) or
  // reaches `limit`, storing the state at each later knot in `states`; each point flown into
  // `points` where given. +inf where it runs aground or leaves the forecast.
  double fly(const std::vector<double>& turn, std::size_t m, std::vector<KnotState>& states, UtcSeconds limit,
             std::vector<TrajectoryPoint>* points) const {
    KnotState s = states[m];
    std::size_t k = m;
    const std::size_t last = knots_.size() - 1;
    while (s.t < limit) {
      double u, v;
      if (!current_.current(s.t, s.x, s.y, u, v)) return kInf;
      const UtcSeconds next_knot = k < last ? knots_[k + 1] : kInf;
      const double dt = std::min(step_m_ / (r_ + length(u, v)), next_knot - s.t);
      const double tm = s.t + 0.5 * dt;
      const double w = k < last ? std::clamp((tm - knots_[k]) / (knots_[k + 1] - knots_[k]), 0.0, 1.0) : 0.0;
      const double deg = seed_heading(tm) + (k < last ? (1 - w) * turn[k] + w * turn[k + 1] : turn[last]);
      const double ex = std::sin(deg * kRadPerDeg), ey = std::cos(deg * kRadPerDeg);
      double um, vm;
      const double xm = s.x + 0.5 * dt * (u + r_ * ex), ym = s.y + 0.5 * dt * (v + r_ * ey);
      if (!current_.current(tm, xm, ym, um, vm)) return kInf;
      const double xf = s.x + dt * (um + r_ * ex), yf = s.y + dt * (vm + r_ * ey);
      double there;
      if (!path_leg_clear(current_, s.t, s.t + dt, s.x, s.y, xf, yf, s.clearance, &there)) return kInf;
      const double sx = xf - s.x, sy = yf - s.y, seg = length(sx, sy);
      if (points) points->push_back({s.t, s.x, s.y, compass_heading_deg(ex, ey), seg / dt, s.length_m});
      if (target_.meets(s.x, s.y, sx, sy)) {
        const double f = target_.entry_fraction(s.x, s.y, sx, sy);
        if (points)
          points->push_back({s.t + f * dt, s.x + f * sx, s.y + f * sy, compass_heading_deg(ex, ey), seg / dt,
                             s.length_m + f * seg});
        return s.t + f * dt;
      }
      s = {s.t + dt, xf, yf, s.length_m + seg, there};
      if (s.t >= next_knot - kTimeSlack_s) {
        s.t = next_knot;
        states[++k] = s;
      }
    }
    return kInf;
  }

 private:
  double seed_heading(UtcSeconds t) const {
    const auto after = std::upper_bound(seed_.begin(), seed_.end(), t,
                                        [](UtcSeconds a, const TrajectoryPoint& p) { return a < p.time; });
    return after == seed_.begin() ? seed_.front().heading_deg : std::prev(after)->heading_deg;
  }
  const CurrentSampler& current_;
  const TargetDisc& target_;
  const std::vector<TrajectoryPoint>& seed_;
  std::vector<UtcSeconds> knots_;
  double r_, step_m_;
};

}  // namespace

Trajectory polish_path(const Trajectory& seed, const CurrentSampler& current, const TargetDisc& target,
                       double speed_mps, const PolishOptions& options) {
  if (seed.status != TrajectoryStatus::reached || seed.points.size() < 3 || !(seed.travel_time_s() > 0)) return seed;
  const PlaneGrid& g = current.flow().grid;
  const double step_m = options.step_length_m > 0 ? options.step_length_m : 0.5 * std::min(g.dx_m, g.dy_m);
  const double h = std::max(options.min_knot_s, seed.travel_time_s() / std::max(1, options.max_knots - 1));
  // The knots: the seed's points at least h apart, the disc's entry (its last point) not one.
  std::vector<std::size_t> at_point{0};
  for (std::size_t p = 1; p + 1 < seed.points.size(); ++p)
    if (seed.points[p].time >= seed.points[at_point.back()].time + h) at_point.push_back(p);
  std::vector<UtcSeconds> knot_times;
  std::vector<KnotState> states;
  for (std::size_t p : at_point) {
    const TrajectoryPoint& q = seed.points[p];
    knot_times.push_back(q.time);
    states.push_back({q.time, q.x_m, q.y_m, q.path_length_m});
  }
  const std::size_t knots = knot_times.size();
  const Flier flier(current, target, seed, knot_times, speed_mps, step_m);

  // Each try is cut at the best arrival so far: only a quicker path is of use. `anchor`: the
  // first knot a kept try changed the path from (the seed's points before it are kept).
  std::vector<double> turn(knots);  // zeros: the seed
  std::vector<KnotState> trial_states(knots);
  double best = seed.arrival;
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
        if (knot_times[from] >= best) break;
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
            const double a = flier.fly(turn, from, trial_states, best, nullptr);
            if (!(a < best - kTimeSlack_s)) break;
            best = a, helped = true;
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
  const double arrival = flier.fly(turn, anchor, states, best + 1, &out.points);
  if (!(arrival < seed.arrival)) return seed;
  out.arrival = arrival;
  out.status = TrajectoryStatus::reached;
  out.path_length_m = out.points.back().path_length_m;
  return out;
}

}  // namespace tideplan
