#include "core/flow/flow_regrid.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/flow/water_clearance.hpp"

namespace tideplan {

void regrid_time(const RegridPlan& plan, const float* east, const float* north, const std::uint8_t* wet,
                 const float* level, const float* bed_depth, float* u, float* v, float* clearance,
                 std::uint8_t* obstacle) {
  const auto& W = plan.interpolation->weights;
  const Eigen::Index nodes = W.rows();
  const bool depth_rule = plan.rules.min_depth_m > 0 && bed_depth;
  // y = W x for the four fields at once, row by row of the compressed matrix: serial, since
  // callers run time steps in parallel.
  const int* outer = W.outerIndexPtr();
  const int* inner = W.innerIndexPtr();
  const float* weight = W.valuePtr();
  Eigen::Matrix<float, Eigen::Dynamic, 4> y(nodes, 4);
  // The model's own footprint: a point is wet when the cell whose centre is nearest (the
  // largest weight) is wet, so the shoreline runs along the model's cell edges, where the
  // largest wet and dry weights are equal; their difference is a level of it.
  const float unknown = std::numeric_limits<float>::quiet_NaN();
  std::vector<float> wet_level(nodes, unknown), depth_level(nodes, unknown);
  for (Eigen::Index n = 0; n < nodes; ++n) {
    float a = 0, b = 0, c = 0, d = 0, most_wet = 0, most_dry = 0;
    for (int e = outer[n]; e < outer[n + 1]; ++e) {
      const int p = inner[e];
      if (!wet[p]) {
        most_dry = std::max(most_dry, weight[e]);
        continue;
      }
      const float w = weight[e];
      most_wet = std::max(most_wet, w);
      a += w;
      b += w * east[p];
      c += w * north[p];
      if (depth_rule) d += w * (bed_depth[p] + (level ? level[p] : 0.0f));
    }
    y(n, 0) = a, y(n, 1) = b, y(n, 2) = c, y(n, 3) = d;
    if (plan.interpolation->inside[n]) wet_level[n] = most_wet - most_dry;
  }
  for (Eigen::Index n = 0; n < nodes; ++n) {
    u[n] = v[n] = 0;
    if (!plan.interpolation->inside[n]) continue;
    const float share = y(n, 0);
    // Land keeps no current, so none is smeared into water (a node with no wet cell around).
    if (share <= 0) continue;
    const double e = y(n, 1) / share, no = y(n, 2) / share;
    if (depth_rule) depth_level[n] = static_cast<float>(y(n, 3) / share - plan.rules.min_depth_m);
    const double c = plan.east_cos[n], s = plan.east_sin[n];
    u[n] = static_cast<float>(e * c - no * s);
    v[n] = static_cast<float>(e * s + no * c);
  }
  const std::size_t count = static_cast<std::size_t>(nodes);
  if (plan.fixed_clearance.empty()) std::fill(clearance, clearance + count, static_cast<float>(kClearanceCells * std::min(plan.grid.dx_m, plan.grid.dy_m)));
  else std::copy(plan.fixed_clearance.begin(), plan.fixed_clearance.end(), clearance);
  std::vector<float> from_level;
  auto add = [&](const std::vector<float>& lv) {
    clearance_from_level(plan.grid, lv.data(), kClearanceCells, from_level);
    for (std::size_t n = 0; n < count; ++n) clearance[n] = std::min(clearance[n], from_level[n]);
  };
  if (plan.rules.model_land) add(wet_level);
  if (depth_rule) add(depth_level);
  for (std::size_t n = 0; n < count; ++n) obstacle[n] = clearance[n] <= 0;
}

}  // namespace tideplan
