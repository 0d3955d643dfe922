#include "planners/energy_trajectory.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "core/plane_length.hpp"
#include "core/solver/target_approach.hpp"
#include "core/solver/value_solver.hpp"
#include "planners/lookahead_path.hpp"
#include "planners/midpoint_step.hpp"
#include "planners/path_polish.hpp"
#include "planners/trajectory.hpp"

namespace tideplan {
namespace {

// How long a path holds the speed it chose before choosing again. From 1282 sado-energy paths,
// within 1 % of E: 92.7 % at 5 min, 92.0-92.3 % at 1, 2 and 10 min (with the speed of the DP step,
// before the Hamiltonian's: 84-87 % at 5 min, 81 % at 1-2 min, 73 % choosing at every two-cell step).
constexpr double kDecisionS = 300;
constexpr double kInfinity = std::numeric_limits<double>::infinity();
// A piece whose energy and E at its end exceed E at its start by more than this share was flown
// at the wrong speed: every candidate speed is flown and the cheapest piece kept. Of 1050
// sado-energy paths, within 1 % of E: 95.0 % at 1e-3, 95.9 % at 5e-4 and 2e-4, 95.5 % at 0.
// (docs/energy.md)
constexpr double kPieceTolerance = 5e-4;

struct Choice {
  double cost = std::numeric_limits<double>::infinity();  // c dt + E at the foot, or c T on arriving
  double ex = 1, ey = 0, xf = 0, yf = 0, dt = 0;
  std::size_t speed = 0;
  bool arrives = false;
};

// The speed to hold from (t, x): the one that minimises the Hamiltonian c(s) - s |grad E| (for the
// optimal heading -grad E / |grad E|, here (ex, ey), the HJB's other terms do not depend on s),
// |grad E| by a central difference of half a cell along the descent; nullopt where E does not
// fall along it.
// From 1282 sado-energy paths, 93 % within 1 % of E with it, 87 % with the speed of the DP step
// of two cells (whose foot lies a few metres away at the slow speeds along a bank, where E's
// differences are the interpolation's: paths crept along the shore at 0.3 m/s).
std::optional<std::size_t> speed_from_gradient(const ValueSampler& energy, const RunningCost& cost, UtcSeconds t,
                                               double x, double y, double ex, double ey) {
  const double h = 0.5 * std::min(energy.value_function().grid.dx_m, energy.value_function().grid.dy_m);
  const auto behind = energy.value_near_front(t, x - h * ex, y - h * ey);
  const auto ahead = energy.value_near_front(t, x + h * ex, y + h * ey);
  if (!behind || !ahead || !(*behind > *ahead)) return std::nullopt;
  const double slope = (*behind - *ahead) / (2 * h);
  std::size_t best = 0;
  for (std::size_t k = 1; k < cost.count(); ++k)
    if (cost.rates[k] - cost.speeds_mps[k] * slope < cost.rates[best] - cost.speeds_mps[best] * slope) best = k;
  return best;
}

// Where the final approach was tried (its cost in J) and the energy used until there.
struct ApproachTry {
  FinalApproachStart start;
  double used_j = 0;
};

EnergyPath feedback_energy_path(const ValueSampler& energy, const CurrentSampler& current, const TargetDisc& target,
                                UtcSeconds t0, double x0, double y0, const TargetApproach* approach,
                                ApproachTry& tried) {
  const ValueFunction& vf = energy.value_function();
  if (!vf.chooses_speed()) throw std::logic_error("least_energy_path: the value function does not choose its speed");
  const RunningCost& cost = vf.cost;
  EnergyPath out;
  Trajectory& tr = out.path;
  tr.departure = t0;
  auto record = [&](UtcSeconds t, double x, double y, double ex, double ey, double sog, double speed) {
    TrajectoryPoint q{t, x, y, compass_heading_deg(ex, ey), sog, tr.path_length_m};
    q.speed_through_water_mps = speed;
    q.energy_used_j = out.energy_used_j;
    tr.points.push_back(q);
  };
  if (target.contains(x0, y0)) {
    tr.status = TrajectoryStatus::reached;
    tr.arrival = t0;
    record(t0, x0, y0, 0, 1, 0, 0);
    return out;
  }
  const auto E0 = energy.value_near_front(t0, x0, y0);
  if (!E0) return out;  // unreachable
  out.expected_energy_j = *E0;
  tr.status = TrajectoryStatus::lost;
  // The slowest cost rate bounds the time any path within 1.5 E0 can take.
  const UtcSeconds t_limit = std::min(vf.horizon_end, t0 + 1.5 * *E0 / cost.rates.front() + 3600.0);
  // Steps of two cells over ground: from 334 Sado cells 73-75 % of the paths use within 1 % of
  // E, against 70 % with half-cell steps (69 % at a quarter cell, 74 % at three cells, 72 % at six).
  const double L = 2 * std::min(vf.grid.dx_m, vf.grid.dy_m);
  const double s_top = cost.top_speed();

  double x = x0, y = y0;
  UtcSeconds t = t0;
  bool approach_tried = approach == nullptr;
  while (t < t_limit) {
    double u, v;
    if (!current.current(t, x, y, u, v)) return out;
    // First within the approach's reach: its best law from here at the top speed, priced at that
    // speed's rate, to compare with the way in flown (least_energy_path).
    if (!approach_tried && target.distance_to_centre(x, y) - target.radius_m <= approach->reach_m()) {
      approach_tried = true;
      // This state is not recorded yet: the flown path starts with it.
      tried = {try_final_approach(*approach, t, x, y, cost.top_rate() * (t_limit - t), tr.points.size(), tr.path_length_m),
               out.energy_used_j};
    }
    const double dt = L / (s_top + length(u, v));
    Choice best;
    const double dcx = target.x_m - x, dcy = target.y_m - y;
    // Arriving within the step, at any speed: exact for the local current.
    for (std::size_t k = 0; k < cost.count(); ++k) {
      const double s = cost.speeds_mps[k];
      const double T = arrival_time_uniform(dcx, dcy, u, v, s, target.radius_m);
      if (!(T <= dt) || !(cost.rates[k] * T < best.cost)) continue;
      const double ax = x + u * T, ay = y + v * T, toward = std::hypot(target.x_m - ax, target.y_m - ay);
      const double ex = toward > 0 ? (target.x_m - ax) / toward : 1, ey = toward > 0 ? (target.y_m - ay) / toward : 0;
      const double xf = ax + s * T * ex, yf = ay + s * T * ey;
      if (path_leg_clear(current, t, t + T, x, y, xf, yf)) best = {cost.rates[k] * T, ex, ey, xf, yf, T, k, true};
    }
    // A decision interval at speed k flown by E's feedback law, and what it costs with E at its end.
    auto fly_piece = [&](UtcSeconds t0, double x0, double y0, std::size_t k) {
      TrajectoryOptions hold;
      hold.max_duration_s = kDecisionS;
      hold.speed_mps = cost.speeds_mps[k];
      return optimal_trajectory(energy, current, target, t0, x0, y0, hold);
    };
    auto piece_score = [&](const Trajectory& piece, UtcSeconds t0, std::size_t k) {
      if (piece.points.size() < 2 || !(piece.points.back().time > t0)) return kInfinity;
      const TrajectoryPoint& last = piece.points.back();
      const double used = cost.rates[k] * (last.time - t0);
      if (piece.status == TrajectoryStatus::reached) return used;
      const auto e = energy.value_near_front(last.time, last.x_m, last.y_m);
      return e ? used + *e : kInfinity;
    };
    auto try_heading = [&](double ex, double ey) {
      for (std::size_t k = 0; k < cost.count(); ++k) {
        const double s = cost.speeds_mps[k];
        double xf, yf;
        if (!midpoint_step(current, t, x, y, u, v, s, ex, ey, dt, xf, yf)) continue;
        const auto later = energy.value_near_front(t + dt, xf, yf);
        if (!later) continue;
        const double c = cost.rates[k] * dt + *later;
        if (c < best.cost && path_leg_clear(current, t, t + dt, x, y, xf, yf)) best = {c, ex, ey, xf, yf, dt, k, false};
      }
    };
    double ex0, ey0;
    const bool descends = energy.descent(t, x, y, ex0, ey0);
    if (descends) {
      for (double a : {0.0, 0.05, -0.05, 0.15, -0.15, 0.3, -0.3, 0.6, -0.6})
        try_heading(std::cos(a) * ex0 - std::sin(a) * ey0, std::sin(a) * ex0 + std::cos(a) * ey0);
    }
    if (!std::isfinite(best.cost)) {  // no clear step near the descent: every heading
      for (int m = 0; m < 48; ++m) {
        const double a = 2 * std::numbers::pi * m / 48;
        try_heading(std::cos(a), std::sin(a));
      }
    }
    if (!std::isfinite(best.cost)) return out;
    const double s = cost.speeds_mps[best.speed], sog = length(best.xf - x, best.yf - y) / best.dt;
    const std::size_t hold_speed =
        (descends ? speed_from_gradient(energy, cost, t, x, y, ex0, ey0) : std::nullopt).value_or(best.speed);
    // Not arriving in this step: hold the chosen speed for a decision interval, flying E's
    // feedback law (the optimal heading at any speed, planners/trajectory.hpp), as the depth
    // paths hold a depth; a piece that comes out over E is flown again at every speed
    // (kPieceTolerance); where none will do, the step itself.
    if (!best.arrives) {
      std::size_t held = hold_speed;
      Trajectory piece = fly_piece(t, x, y, held);
      double score = piece_score(piece, t, held);
      const auto here = energy.value_near_front(t, x, y);
      const bool as_predicted = !here || score <= *here * (1 + kPieceTolerance);
      if (!as_predicted) {
        for (std::size_t k = 0; k < cost.count(); ++k) {
          if (k == hold_speed) continue;
          Trajectory other = fly_piece(t, x, y, k);
          const double c = piece_score(other, t, k);
          if (c < score) score = c, held = k, piece = std::move(other);
        }
      }
      // Not even the cheapest piece as E predicts: the update's own step, where that is cheaper.
      if ((as_predicted || score <= best.cost) && piece.points.size() >= 2 && piece.points.back().time > t) {
        const double held_speed = cost.speeds_mps[held];
        const double used0 = out.energy_used_j;
        // The piece's points as they are, with this path's length, speed and energy so far.
        auto keep = [&](const TrajectoryPoint& a) {
          TrajectoryPoint q = a;
          q.path_length_m = tr.path_length_m;
          q.speed_through_water_mps = held_speed;
          q.energy_used_j = out.energy_used_j = used0 + cost.rates[held] * (a.time - t);
          tr.points.push_back(q);
        };
        for (std::size_t q = 0; q + 1 < piece.points.size(); ++q) {
          const TrajectoryPoint& a = piece.points[q];
          keep(a);
          tr.path_length_m += length(piece.points[q + 1].x_m - a.x_m, piece.points[q + 1].y_m - a.y_m);
        }
        const TrajectoryPoint& last = piece.points.back();
        out.energy_used_j = used0 + cost.rates[held] * (last.time - t);
        if (piece.status == TrajectoryStatus::reached) {
          keep(last);
          tr.arrival = last.time;
          tr.status = TrajectoryStatus::reached;
          return out;
        }
        t = last.time, x = last.x_m, y = last.y_m;
        continue;
      }
    }
    record(t, x, y, best.ex, best.ey, sog, s);  // the step's start, with its speed and heading
    tr.path_length_m += length(best.xf - x, best.yf - y);
    out.energy_used_j += cost.rates[best.speed] * best.dt;
    t += best.dt;
    x = best.xf, y = best.yf;
    if (best.arrives || target.contains(x, y)) {
      tr.arrival = t;
      tr.status = TrajectoryStatus::reached;
      record(t, x, y, best.ex, best.ey, sog, s);
      return out;
    }
  }
  return out;
}

}  // namespace

TargetApproach energy_final_approach(const FlowField& flow, const TargetDisc& target, const RunningCost& cost,
                                     const SolverSettings& solved_with) {
  return TargetApproach(flow, target, cost.top_speed(), nullptr, flown_approach_options(solved_with, cost.top_rate()));
}

namespace {

// The least-energy path: E's feedback law, and its final approach where that uses less.
EnergyPath energy_steered_path(const ValueSampler& energy, const CurrentSampler& current, const TargetDisc& target,
                               UtcSeconds t0, double x0, double y0, const TargetApproach* final_approach) {
  ApproachTry tried;
  EnergyPath out = feedback_energy_path(energy, current, target, t0, x0, y0, final_approach, tried);
  Trajectory& tr = out.path;
  const FinalApproachStart& a = tried.start;
  if (!a.found || (tr.status == TrajectoryStatus::reached && out.energy_used_j - tried.used_j <= a.cost)) return out;
  if (fly_final_approach(*final_approach, a, tr) == ApproachFlight::failed) return out;
  // Flown at the top speed from there.
  const RunningCost& cost = energy.value_function().cost;
  for (std::size_t k = a.points; k < tr.points.size(); ++k) {
    tr.points[k].speed_through_water_mps = cost.top_speed();
    tr.points[k].energy_used_j = tried.used_j + cost.top_rate() * (tr.points[k].time - a.t);
  }
  out.energy_used_j = tr.points.back().energy_used_j;
  return out;
}

// A path over E by more than this share tries the look-ahead path on E too (2026-12-22: 31 of the
// 334 sado-energy test paths).
constexpr double kLookaheadWhenOver = 0.005;

// The full-speed plan (FullSpeedPlan) where it uses less than `out`, E's own path.
EnergyPath full_speed_if_cheaper(EnergyPath out, const ValueSampler& energy, const CurrentSampler& current,
                                 const TargetDisc& target, UtcSeconds t0, double x0, double y0,
                                 const FullSpeedPlan* full_speed) {
  if (!full_speed || out.path.status == TrajectoryStatus::unreachable) return out;
  const RunningCost& cost = energy.value_function().cost;
  TrajectoryOptions o;
  o.final_approach = full_speed->final_approach;
  // From the start only: from points along E's path every decision interval as well took one
  // more of 334 sado-energy paths within 1 % of E, for four times the paths' cost.
  Trajectory fast = optimal_trajectory(full_speed->least_time, current, target, t0, x0, y0, o);
  if (fast.status != TrajectoryStatus::reached) return out;
  const double used = cost.top_rate() * fast.travel_time_s();
  if (out.path.status == TrajectoryStatus::reached && !(used < out.energy_used_j)) return out;
  for (TrajectoryPoint& q : fast.points) {
    q.speed_through_water_mps = cost.top_speed();
    q.energy_used_j = cost.top_rate() * (q.time - t0);
  }
  fast.expected_time_s = out.path.expected_time_s;
  out.path = std::move(fast);
  out.energy_used_j = used;
  return out;
}

}  // namespace

EnergyPath least_energy_path(const ValueSampler& energy, const CurrentSampler& current, const TargetDisc& target,
                             UtcSeconds t0, double x0, double y0, const TargetApproach* final_approach,
                             const FullSpeedPlan* full_speed) {
  EnergyPath out = full_speed_if_cheaper(energy_steered_path(energy, current, target, t0, x0, y0, final_approach),
                                         energy, current, target, t0, x0, y0, full_speed);
  if (out.path.status == TrajectoryStatus::unreachable) return out;
  // Where both miss E, the look-ahead paths on E (planners/lookahead_path.hpp), the cheapest kept.
  const ValueFunction& vf = energy.value_function();
  const double expected_time_s = out.path.expected_time_s;
  LookaheadOptions lo;
  for (const double seconds : kLookaheadHorizons_s) {
    if (out.path.status == TrajectoryStatus::reached && out.energy_used_j <= (1 + kLookaheadWhenOver) * out.expected_energy_j)
      break;
    lo.lookahead_s = seconds;
    Trajectory ahead = lookahead_path(energy, current, target, t0, x0, y0, vf.cost, vf.horizon_end - t0, lo);
    if (ahead.status != TrajectoryStatus::reached || ahead.points.empty()) continue;
    const double used = ahead.points.back().energy_used_j;
    if (out.path.status == TrajectoryStatus::reached && !(used < out.energy_used_j)) continue;
    ahead.expected_time_s = expected_time_s;
    out.path = std::move(ahead);
    out.energy_used_j = used;
  }
  // Still over E: the cheapest polished at its own speeds (planners/path_polish.hpp).
  if (out.path.status == TrajectoryStatus::reached && out.energy_used_j > (1 + kLookaheadWhenOver) * out.expected_energy_j) {
    Trajectory polished = polish_path(out.path, current, target, vf.cost, vf.horizon_end);
    if (polished.status == TrajectoryStatus::reached && polished.points.back().energy_used_j < out.energy_used_j) {
      out.energy_used_j = polished.points.back().energy_used_j;
      out.path = std::move(polished);
    }
  }
  return out;
}

}  // namespace tideplan
