#pragma once
// Deployment maps (docs/planners.md): for every cell the best departure time t*(x) within the
// allowed departures, the least time to target V(t*, x), the arrival time t* + V and the
// velocity gain s / (r V) - 1 of the optimal path from (t*(x), x) (s its length over ground:
// negative where the current opposes the vehicle).
#include <cstddef>
#include <vector>

#include "core/products/deployment.hpp"
#include "core/products/map_layer.hpp"
#include "core/target.hpp"
#include "core/flow/current_sampler.hpp"
#include "planners/departure_choice.hpp"
#include "planners/value_sampler.hpp"

namespace tideplan {

struct DeploymentOptions {
  std::vector<DepartureInterval> allowed;  // empty: the whole window
  bool velocity_gain = true;
  // Step of the gain map's path integration over ground (midpoint rule); 0 = two grid cells:
  // 0.4 of the time of one-cell RK4 steps, the gain within 0.009 of 50 m RK4 steps at the 99th
  // percentile on Sado (docs/planners.md), below what V's own error moves it.
  double gain_step_length_m = 0;
  int threads = 0;  // 0 = OpenMP default
};

DeploymentMaps deployment_maps(const ValueSampler& value, const CurrentSampler& current,
                               const TargetDisc& target, const DeploymentOptions& options);

// The deployment maps as described layers (maps.nc variables and GeoTIFFs).
std::vector<MapLayer> deployment_layers(const DeploymentMaps& maps);

// The velocity gain part alone, from given departure times and values (NaN departure = skip).
void velocity_gain_map(const ValueSampler& value, const CurrentSampler& current, const TargetDisc& target,
                       const std::vector<double>& departure, const std::vector<float>& time_to_target_s,
                       double step_length_m, int threads, std::vector<float>& gain,
                       std::vector<float>& path_length_m, std::size_t& lost);

}  // namespace tideplan
