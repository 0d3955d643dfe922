#include "planners/best_deployment.hpp"

#include <cmath>

namespace tideplan {

std::optional<BestDeployment> best_deployment(const DeploymentMaps& maps, const TargetDisc& target,
                                              const std::vector<std::uint8_t>& candidate) {
  const PlaneGrid& g = maps.grid;
  std::optional<BestDeployment> best;
  std::size_t count = 0;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const std::size_t p = g.index(i, j);
      const float v = maps.time_to_target_s[p];
      if (!std::isfinite(v) || !std::isfinite(maps.deploy_time[p])) continue;
      if (!candidate.empty() && !candidate[p]) continue;
      if (target.contains(g.x(i), g.y(j))) continue;
      ++count;
      if (best && !(v < best->time_to_target_s)) continue;
      best = BestDeployment{i, j, g.x(i), g.y(j), maps.deploy_time[p], maps.arrival_time[p], v,
                            maps.velocity_gain[p], 0};
    }
  if (best) best->candidates = count;
  return best;
}

}  // namespace tideplan
