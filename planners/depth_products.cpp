#include "planners/depth_products.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "planners/departure_choice.hpp"
#include "planners/depth_trajectory.hpp"

namespace tideplan {
namespace {

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1) + 0.5))];
}

// The depth plan: the candidate cell of least L(t*_D) (ties: the earliest departure, then the
// first cell), flown choosing the depth, and the best single depth held from there.
void plan_depth(const DeriveRequest& request, const TravelDepths& depths, const std::vector<ValueFunction>& chosen,
                const std::vector<const FlowField*>& flows, const std::vector<double>& v_d,
                const std::vector<double>& t_d, const std::vector<double>& z_d, const std::vector<double>& v_fixed,
                const std::vector<double>& z_fixed, const std::vector<std::vector<float>>& L_held,
                const DepartureChoice& choice, double limit, DepthSummary& sum, DerivedProducts& out,
                std::vector<DeriveNote>& notes) {
  const PlaneGrid& g = chosen.front().grid;
  std::size_t best = g.size();
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const std::size_t p = g.index(i, j);
      if (!std::isfinite(v_d[p]) || !std::isfinite(z_d[p]) || (!request.candidate.empty() && !request.candidate[p])) continue;
      if (out.target.contains(g.x(i), g.y(j))) continue;
      if (best == g.size() || v_d[p] < v_d[best] || (v_d[p] == v_d[best] && t_d[p] < t_d[best])) best = p;
    }
  if (best == g.size()) {
    notes.push_back({true, "travel depth: no candidate cell reaches the target; no depth plan"});
    return;
  }
  const std::size_t k0 = static_cast<std::size_t>(
      std::find(depths.depths_m.begin(), depths.depths_m.end(), z_d[best]) - depths.depths_m.begin());
  std::vector<CurrentSampler> currents;
  std::vector<ValueSampler> values;
  currents.reserve(flows.size());
  values.reserve(flows.size());
  for (std::size_t k = 0; k < flows.size(); ++k) currents.emplace_back(*flows[k]);
  for (std::size_t k = 0; k < flows.size(); ++k) values.emplace_back(chosen[k], &currents[k]);
  std::vector<const CurrentSampler*> cp;
  std::vector<const ValueSampler*> vp;
  for (std::size_t k = 0; k < flows.size(); ++k) cp.push_back(&currents[k]), vp.push_back(&values[k]);
  sum.planned = true;
  sum.x_m = g.x(static_cast<int>(best % g.nx)), sum.y_m = g.y(static_cast<int>(best / g.nx));
  sum.departure = t_d[best];
  sum.start_depth_m = z_d[best];
  sum.predicted_s = v_d[best];
  DepthPath path = launched_depth_path(vp, cp, depths, out.target, t_d[best], sum.x_m, sum.y_m, k0);
  path.path.expected_time_s = v_d[best];
  sum.flown_s = path.path.status == TrajectoryStatus::reached ? path.path.travel_time_s() : std::nan("");
  sum.depth_changes = path.depth_changes;
  sum.fixed_s = v_fixed[best];
  sum.fixed_depth_m = z_fixed[best];
  sum.fixed_departure = std::nan("");
  if (std::isfinite(z_fixed[best])) {
    const std::size_t kf = static_cast<std::size_t>(
        std::find(depths.depths_m.begin(), depths.depths_m.end(), z_fixed[best]) - depths.depths_m.begin());
    const BestDeparture h = choice.best(&L_held[kf][best], g.size(), limit);
    if (h.found) sum.fixed_departure = h.time;
  }
  NamedTrajectory t;
  t.name = "depth/" + request.vehicle_name;
  t.mismatch_s = std::numeric_limits<double>::quiet_NaN();  // no leader to meet
  t.speed_mps = chosen.front().speed_mps;
  t.path = std::move(path.path);
  out.trajectories.push_back(std::move(t));
  // Where choosing the depth pays most, its path too ("depth-gain/<vehicle>"): how it does.
  const std::size_t gain = g.index(sum.max_saving_i, sum.max_saving_j);
  if (sum.max_saving_s > 60 && gain != best && std::isfinite(z_d[gain])) {
    const std::size_t kg = static_cast<std::size_t>(
        std::find(depths.depths_m.begin(), depths.depths_m.end(), z_d[gain]) - depths.depths_m.begin());
    DepthPath p = launched_depth_path(vp, cp, depths, out.target, t_d[gain], g.x(sum.max_saving_i), g.y(sum.max_saving_j), kg);
    NamedTrajectory tg;
    tg.name = "depth-gain/" + request.vehicle_name;
    tg.mismatch_s = std::numeric_limits<double>::quiet_NaN();
    tg.speed_mps = t.speed_mps;
    char gbuf[200];
    std::snprintf(gbuf, sizeof gbuf, "depth-gain path: L predicts %.0f s, flown %.0f s with %d depth changes",
                  v_d[gain], p.path.status == TrajectoryStatus::reached ? p.path.travel_time_s() : NAN, p.depth_changes);
    notes.push_back({false, gbuf});
    tg.path = std::move(p.path);
    out.trajectories.push_back(std::move(tg));
  }
  char buf[300];
  std::snprintf(buf, sizeof buf,
                "depth plan: from (%.0f, %.0f) diving to %g m, L predicts %.0f s, flown %.0f s with %d depth changes; "
                "the best single depth (%g m) from there %.0f s",
                sum.x_m, sum.y_m, sum.start_depth_m, sum.predicted_s, sum.flown_s, sum.depth_changes, sum.fixed_depth_m,
                sum.fixed_s);
  notes.push_back({false, buf});
}

}  // namespace

void launch_value(const TravelDepths& depths, const std::vector<ValueFunction>& by_depth, std::vector<float>& value,
                  std::vector<int>& depth) {
  const ValueFunction& first = by_depth.front();
  const std::size_t n = first.layer_size(), layers = first.departures.size();
  const float M = static_cast<float>(first.unreachable_s);
  value.assign(n * layers, M);
  depth.assign(n * layers, -1);
  for (std::size_t k = 0; k < by_depth.size(); ++k) {
    const ValueFunction& V = by_depth[k];
    const double dive = depths.descent_time_s(k);
    for (std::size_t d = 0; d < layers; ++d) {
      // V_k at t + dive, linear between departure layers (the last layer: held).
      const double step = d + 1 < layers ? V.departures[d + 1] - V.departures[d] : 1;
      const double w = d + 1 < layers ? std::min(1.0, dive / step) : 0;
      const float* a = V.layer(d);
      const float* b = V.layer(std::min(d + 1, layers - 1));
      for (std::size_t p = 0; p < n; ++p) {
        if (!V.reachable(a[p])) continue;
        // The last layer that reaches: V at t itself (the front moves by less than a dive).
        const double wp = V.reachable(b[p]) ? w : 0;
        const float L = static_cast<float>(dive + (1 - wp) * a[p] + wp * b[p]);
        if (L < value[d * n + p]) value[d * n + p] = L, depth[d * n + p] = static_cast<int>(k);
      }
    }
  }
}

void derive_depth_products(const DeriveRequest& request, const TravelDepths& depths,
                           const std::vector<ValueFunction>& chosen, const std::vector<ValueFunction>& held,
                           const std::vector<const FlowField*>& flows, DerivedProducts& out,
                           std::vector<DeriveNote>& notes) {
  const MapLayer* average = out.layer("time_to_target");
  if (!average) throw std::logic_error("derive_depth_products: the deployment maps come first");
  const ValueFunction& V0 = chosen.front();
  const PlaneGrid& g = V0.grid;
  const std::size_t n = g.size();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<float> L;
  std::vector<int> start;
  launch_value(depths, chosen, L, start);
  DepthByDeparture by_departure;
  by_departure.departures = V0.departures;
  by_departure.depth_m.assign(start.size(), std::numeric_limits<float>::quiet_NaN());
  for (std::size_t q = 0; q < start.size(); ++q)
    if (start[q] >= 0) by_departure.depth_m[q] = static_cast<float>(depths.depths_m[start[q]]);
  out.depth_by_departure = std::move(by_departure);
  // Each depth held, launched the same way.
  std::vector<std::vector<float>> L_held(held.size());
  for (std::size_t k = 0; k < held.size(); ++k) {
    TravelDepths one = depths;
    one.depths_m = {depths.depths_m[k]};
    std::vector<int> ignored;
    launch_value(one, {held[k]}, L_held[k], ignored);
  }
  const DepartureChoice choice(V0.departures, request.allowed, V0.horizon_end);
  const double limit = 0.5 * V0.unreachable_s;
  std::vector<double> t_d(n, nan), v_d(n, nan), z_d(n, nan), z_fixed(n, nan), v_fixed(n, nan), saving(n, nan),
      vs_average(n, nan);
  DepthSummary sum;
  sum.depths_m = depths.depths_m;
  sum.vertical_speed_mps = depths.vertical_speed_mps;
  sum.cells_starting_at.assign(depths.count(), 0);
  std::vector<double> savings, against_average;
  for (std::size_t p = 0; p < n; ++p) {
    const BestDeparture b = choice.best(&L[p], n, limit);
    if (!b.found) continue;
    t_d[p] = b.time;
    v_d[p] = b.value_s;
    // The depth to dive to: the one of least L at the departure layer nearest t*_D.
    std::size_t layer = 0;
    for (std::size_t d = 1; d < V0.departures.size(); ++d)
      if (std::fabs(V0.departures[d] - b.time) < std::fabs(V0.departures[layer] - b.time)) layer = d;
    if (start[layer * n + p] >= 0) {
      z_d[p] = depths.depths_m[start[layer * n + p]];
      ++sum.cells_starting_at[start[layer * n + p]];
    }
    // The best depth held throughout, at its own best departure.
    for (std::size_t k = 0; k < held.size(); ++k) {
      const BestDeparture h = choice.best(&L_held[k][p], n, limit);
      if (!h.found) continue;
      const double v = h.value_s;
      if (!(v >= v_fixed[p])) v_fixed[p] = v, z_fixed[p] = depths.depths_m[k];
    }
    if (std::isfinite(v_fixed[p])) {
      saving[p] = v_fixed[p] - v_d[p];
      savings.push_back(saving[p]);
      sum.cells_saving_minute += saving[p] > 60;
      if (saving[p] > sum.max_saving_s) {
        sum.max_saving_s = saving[p];
        sum.max_saving_share = saving[p] / v_fixed[p];
        sum.max_saving_i = static_cast<int>(p % g.nx), sum.max_saving_j = static_cast<int>(p / g.nx);
      }
    }
    if (std::isfinite(average->values[p])) {
      vs_average[p] = average->values[p] - v_d[p];
      against_average.push_back(vs_average[p]);
      sum.cells_average_off_minute += std::fabs(vs_average[p]) > 60;
    }
    ++sum.cells;
  }
  sum.median_saving_s = quantile(savings, 0.5);
  sum.p95_saving_s = quantile(savings, 0.95);
  sum.median_vs_average_s = quantile(against_average, 0.5);
  using enum LayerValues;
  using enum LayerRamp;
  out.layers.push_back(make_layer("depth_deploy_time", "best departure time t*_D choosing the travel depth (least L)", "",
                                  utc_time, "t*_D: best departure time choosing the depth", sequential, t_d));
  out.layers.push_back(make_layer("depth_time_to_target",
                                  "least time to the target L(t*_D, x), launched at the surface and choosing the travel "
                                  "depth on the way",
                                  "s", quantity, "time to target choosing the depth, s", sequential, v_d));
  out.layers.push_back(make_layer("depth_at_departure", "travel depth to dive to at t*_D", "m", quantity,
                                  "depth to dive to at t*_D, m", sequential, z_d));
  out.layers.push_back(make_layer("best_fixed_depth", "the single travel depth held throughout that reaches the target soonest",
                                  "m", quantity, "best single depth held, m", sequential, z_fixed));
  out.layers.push_back(make_layer("fixed_depth_time_to_target", "least time to the target holding the best single depth",
                                  "s", quantity, "", sequential, v_fixed));
  out.layers.push_back(make_layer("depth_saving", "time choosing the depth saves against the best single depth held", "s",
                                  quantity, "time saved choosing the depth, s", sequential, saving));
  out.layers.push_back(make_layer("depth_vs_depth_average",
                                  "plan on the depth-averaged current (time_to_target) minus L(t*_D, x): > 0 where that "
                                  "plan is slower than choosing the depth",
                                  "s", quantity, "depth-averaged plan minus depth plan, s", diverging, vs_average));
  char buf[300];
  std::snprintf(buf, sizeof buf,
                "travel depth: %zu cells reach the target; choosing the depth saves a median %.0f s (95th percentile "
                "%.0f s, at most %.0f s = %.1f %%) against the best single depth, more than a minute in %zu cells",
                sum.cells, sum.median_saving_s, sum.p95_saving_s, sum.max_saving_s, 100 * sum.max_saving_share,
                sum.cells_saving_minute);
  notes.push_back({false, buf});
  plan_depth(request, depths, chosen, flows, v_d, t_d, z_d, v_fixed, z_fixed, L_held, choice, limit, sum, out, notes);
  out.depth = sum;
}

}  // namespace tideplan
