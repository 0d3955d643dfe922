#include "core/flow_regrid.hpp"

#include <Eigen/Core>

#include <cmath>

namespace tideplan {

void regrid_time(const RegridPlan& plan, const float* east, const float* north, const std::uint8_t* wet,
                 const float* level, const float* bed_depth, float* u, float* v, std::uint8_t* obstacle) {
  const auto& W = plan.interpolation->weights;
  const Eigen::Index cells = W.cols(), nodes = W.rows();
  const bool depth_rule = plan.rules.min_depth_m > 0 && bed_depth;
  Eigen::Matrix<float, Eigen::Dynamic, 4> x(cells, 4);
  for (Eigen::Index p = 0; p < cells; ++p) {
    const float w = wet[p] ? 1.0f : 0.0f;
    x(p, 0) = w;
    x(p, 1) = w * east[p];
    x(p, 2) = w * north[p];
    x(p, 3) = depth_rule && wet[p] ? bed_depth[p] + (level ? level[p] : 0.0f) : 0.0f;
  }
  const Eigen::Matrix<float, Eigen::Dynamic, 4> y = W * x;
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
