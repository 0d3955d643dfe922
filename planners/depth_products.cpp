#include "planners/depth_products.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "planners/departure_choice.hpp"

namespace tideplan {
namespace {

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1) + 0.5))];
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
                           DerivedProducts& out, std::vector<DeriveNote>& notes) {
  const MapLayer* average = out.layer("time_to_target");
  if (!average) throw std::logic_error("derive_depth_products: the deployment maps come first");
  const ValueFunction& V0 = chosen.front();
  const PlaneGrid& g = V0.grid;
  const std::size_t n = g.size();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<float> L;
  std::vector<int> start;
  launch_value(depths, chosen, L, start);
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
  out.depth = sum;
}

}  // namespace tideplan
