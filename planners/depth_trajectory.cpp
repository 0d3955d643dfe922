#include "planners/depth_trajectory.hpp"

#include <cmath>

#include "core/plane_length.hpp"
#include "planners/trajectory.hpp"

namespace tideplan {
namespace {

// A change of depth must gain this much (s) over holding it: V's own noise must not make the
// vehicle bob up and down.
constexpr double kChangeGainS = 1.0;
// Between decisions the path holds its depth: a minute, some 60-100 m over ground, a cell.
constexpr double kDecisionS = 60;

}  // namespace

DepthPath depth_path(const std::vector<const ValueSampler*>& values, const std::vector<const CurrentSampler*>& currents,
                     const TravelDepths& depths, const TargetDisc& target, UtcSeconds t0, double x0, double y0,
                     std::size_t k0) {
  DepthPath out;
  Trajectory& tr = out.path;
  tr.departure = t0;
  std::size_t k = k0;
  auto add = [&](const TrajectoryPoint& q0) {
    TrajectoryPoint q = q0;
    q.path_length_m = tr.path_length_m;
    q.depth_m = depths.depths_m[k];
    tr.points.push_back(q);
  };
  const auto V0 = values[k0]->value_near_front(t0, x0, y0);
  if (!V0) return out;  // unreachable
  tr.expected_time_s = *V0;
  tr.status = TrajectoryStatus::lost;
  const UtcSeconds t_limit = std::min(values[k0]->value_function().horizon_end, t0 + 1.5 * *V0 + 3600.0);
  double x = x0, y = y0;
  UtcSeconds t = t0;
  TrajectoryOptions hold;
  hold.max_duration_s = kDecisionS;
  while (t < t_limit) {
    if (target.contains(x, y)) {
      tr.status = TrajectoryStatus::reached;
      tr.arrival = t;
      return out;
    }
    // A change of depth here: the climb or dive drifts with the mean of both depths' currents.
    const auto stay = values[k]->value_near_front(t, x, y);
    double u, v;
    if (!currents[k]->current(t, x, y, u, v)) return out;
    std::size_t change_to = k;
    double change_cost = stay ? *stay - kChangeGainS : INFINITY, xc = x, yc = y, tau_c = 0;
    for (std::size_t j = 0; j < values.size(); ++j) {
      if (j == k) continue;
      double uj, vj;
      if (!currents[j]->current(t, x, y, uj, vj)) continue;
      const double tau = depths.change_time_s(k, j);
      const double xj = x + 0.5 * (u + uj) * tau, yj = y + 0.5 * (v + vj) * tau;
      if (currents[j]->blocked(t + tau, xj, yj)) continue;
      const auto later = values[j]->value_near_front(t + tau, xj, yj);
      if (later && tau + *later < change_cost) change_to = j, change_cost = tau + *later, xc = xj, yc = yj, tau_c = tau;
    }
    if (change_to != k) {
      const double sog = tau_c > 0 ? length(xc - x, yc - y) / tau_c : 0;
      const double heading = tr.points.empty() ? 0 : tr.points.back().heading_deg;
      if (tr.points.empty() || tr.points.back().time < t) add({t, x, y, heading, sog, 0});
      else tr.points.back().depth_m = depths.depths_m[k];
      tr.path_length_m += length(xc - x, yc - y);
      t += tau_c;
      x = xc, y = yc;
      k = change_to;
      add({t, x, y, heading, sog, 0});
      ++out.depth_changes;
      continue;
    }
    if (!stay) return out;
    // Hold the depth until the next decision.
    const Trajectory piece = optimal_trajectory(*values[k], *currents[k], target, t, x, y, hold);
    if (piece.points.size() < 2) return out;
    for (std::size_t q = tr.points.empty() || tr.points.back().time < piece.points.front().time ? 0 : 1;
         q < piece.points.size(); ++q) {
      if (q > 0) tr.path_length_m += length(piece.points[q].x_m - piece.points[q - 1].x_m,
                                            piece.points[q].y_m - piece.points[q - 1].y_m);
      add(piece.points[q]);
    }
    const TrajectoryPoint& last = piece.points.back();
    t = last.time, x = last.x_m, y = last.y_m;
    if (piece.status == TrajectoryStatus::reached) {
      tr.status = TrajectoryStatus::reached;
      tr.arrival = piece.arrival;
      return out;
    }
  }
  return out;
}

DepthPath launched_depth_path(const std::vector<const ValueSampler*>& values,
                              const std::vector<const CurrentSampler*>& currents, const TravelDepths& depths,
                              const TargetDisc& target, UtcSeconds t0, double x0, double y0, std::size_t k0) {
  // The dive is taken in place, as the launch value counts it (planners/depth_products.hpp).
  DepthPath out = depth_path(values, currents, depths, target, t0 + depths.descent_time_s(k0), x0, y0, k0);
  out.path.departure = t0;
  if (!out.path.points.empty()) {
    TrajectoryPoint launch = out.path.points.front();
    launch.time = t0;
    launch.depth_m = 0;
    out.path.points.insert(out.path.points.begin(), launch);
  }
  if (out.path.status != TrajectoryStatus::unreachable) out.path.expected_time_s += depths.descent_time_s(k0);
  return out;
}

}  // namespace tideplan
