#pragma once
// The path of a vehicle choosing its travel depth (docs/depth.md): from a departure (t0, x0) at
// depth k0, every kDecisionS the vehicle either holds its depth, flying the feedback law of V_k
// in that depth's current (planners/trajectory.hpp) until the next decision, or changes to the
// depth j of the least tau + V_j(t + tau, x + drift), when that is quicker than V_k(t, x) by
// more than a second. Points carry the travel depth held from each: the depth profile a
// vehicle can follow.
#include <vector>

#include "core/flow/current_sampler.hpp"
#include "core/products/trajectories.hpp"
#include "core/target.hpp"
#include "core/travel_depths.hpp"
#include "planners/value_sampler.hpp"

namespace tideplan {

struct DepthPath {
  Trajectory path;
  int depth_changes = 0;
};

// values[k], currents[k]: depth k's value function (choosing the depth) and current.
DepthPath depth_path(const std::vector<const ValueSampler*>& values, const std::vector<const CurrentSampler*>& currents,
                     const TravelDepths& depths, const TargetDisc& target, UtcSeconds t0, double x0_m, double y0_m,
                     std::size_t k0);

// The same launched at the surface at t0: the dive to depth k0 first (a point at the surface at
// t0, the path from the travel depth a dive later), as L(t0, x0) counts it.
DepthPath launched_depth_path(const std::vector<const ValueSampler*>& values,
                              const std::vector<const CurrentSampler*>& currents, const TravelDepths& depths,
                              const TargetDisc& target, UtcSeconds t0, double x0_m, double y0_m, std::size_t k0);

}  // namespace tideplan
