#include "core/flow_regrid.hpp"

#include <Eigen/Core>

#include <cmath>

namespace tideplan {

void regrid_time(const RegridPlan& plan, const float* east, const float* north, const std::uint8_t* wet,
                 const float* level, const float* bed_depth, float* u, float* v, std::uint8_t* obstacle) {
  const auto& W = plan.interpolation->weights;
  const Eigen::Index nodes = W.rows();
  const bool depth_rule = plan.rules.min_depth_m > 0 && bed_depth;
  // y = W x for the four fields at once, row by row of the compressed matrix: serial, since
  // callers run time steps in parallel.
  const int* outer = W.outerIndexPtr();
  const int* inner = W.innerIndexPtr();
  const float* weight = W.valuePtr();
  Eigen::Matrix<float, Eigen::Dynamic, 4> y(nodes, 4);
  for (Eigen::Index n = 0; n < nodes; ++n) {
    float a = 0, b = 0, c = 0, d = 0;
    for (int e = outer[n]; e < outer[n + 1]; ++e) {
      const int p = inner[e];
      if (!wet[p]) continue;
      const float w = weight[e];
      a += w;
      b += w * east[p];
      c += w * north[p];
      if (depth_rule) d += w * (bed_depth[p] + (level ? level[p] : 0.0f));
    }
    y(n, 0) = a, y(n, 1) = b, y(n, 2) = c, y(n, 3) = d;
  }
  for (Eigen::Index n = 0; n < nodes; ++n) {
    u[n] = v[n] = 0;
    obstacle[n] = plan.fixed_obstacle.empty() ? 0 : plan.fixed_obstacle[n];
    if (!plan.interpolation->inside[n]) {
      obstacle[n] |= plan.rules.outside_model;
      continue;
    }
    const float share = y(n, 0);
    // Land keeps no current, so none is smeared into it (a node the user opens up with
    // model_land: false still takes the wet cells' current, when it has any).
    if (!wet[plan.interpolation->nearest[n]] && (plan.rules.model_land || share <= 0)) {
      obstacle[n] |= plan.rules.model_land;
      continue;
    }
    const double e = y(n, 1) / share, no = y(n, 2) / share;
    if (depth_rule && y(n, 3) / share < plan.rules.min_depth_m) obstacle[n] = 1;
    const double c = plan.east_cos[n], s = plan.east_sin[n];
    u[n] = static_cast<float>(e * c - no * s);
    v[n] = static_cast<float>(e * s + no * c);
  }
}

}  // namespace tideplan
