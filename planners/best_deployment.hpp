#pragma once
// The deployment an operator is advised to make: among the candidate cells (the scenario's
// candidate area, or all water), the one of least time to target V(t*(x), x) over the allowed
// departures, with its departure time, arrival and velocity gain (docs/planners.md).
#include <cstdint>
#include <optional>
#include <vector>

#include "planners/deployment_maps.hpp"

namespace tideplan {

// `candidate` [y][x]: 1 where deployment is possible; empty = every cell. Cells inside the
// target disc are not deployments. nullopt when no candidate cell can reach the target.
std::optional<BestDeployment> best_deployment(const DeploymentMaps& maps, const TargetDisc& target,
                                              const std::vector<std::uint8_t>& candidate);

}  // namespace tideplan
