#pragma once
// Deployment maps and the best deployment as products (docs/planners.md): what
// planners/deployment_maps.hpp and planners/best_deployment.hpp compute and maps.nc holds.
#include <cstddef>
#include <vector>

#include "core/clock.hpp"
#include "core/grid/plane_grid.hpp"

namespace tideplan {

struct DeploymentMaps {
  PlaneGrid grid;
  // [y][x]; NaN where the target cannot be reached from the cell in the allowed departures.
  std::vector<double> deploy_time;     // t*(x), UTC seconds
  std::vector<float> time_to_target_s;  // V(t*(x), x)
  std::vector<double> arrival_time;    // t* + V
  std::vector<float> velocity_gain;    // s / (r V) - 1; NaN also inside the target and where the path was lost
  std::vector<float> path_length_m;    // s
  std::size_t reachable_cells = 0, paths_lost = 0;
  double gain_seconds = 0;  // wall time of the gain map
};

// The deployment an operator is advised to make: the candidate cell of least time to target.
struct BestDeployment {
  int i = 0, j = 0;
  double x_m = 0, y_m = 0;
  UtcSeconds departure = 0, arrival = 0;
  double time_to_target_s = 0;
  double velocity_gain = 0;  // NaN when the gain path was lost
  std::size_t candidates = 0;  // reachable candidate cells considered
};

}  // namespace tideplan
