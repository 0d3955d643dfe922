#pragma once
// Travel-depth products (docs/depth.md), from the value functions V_k of the vehicle choosing its
// depth and those of each depth held throughout (tideplan-solve's depth folders):
// - the launch value L(t, x) = min over k of [the dive to depth k + V_k(t + dive, x)], the
//   vehicle launched at the surface;
// - the depth to dive to at every departure of the window (a map per departure);
// - maps over the allowed departures: t*_D (least L, ties to the earliest), L(t*_D, x), the depth
//   to dive to then, the best single depth held and its time, what choosing saves against it and
//   against the plan on the depth-averaged current (the deployment maps' time_to_target);
// - the summary of those savings, and the depth plan: the candidate cell of least L flown by
//   planners/depth_trajectory.hpp as the trajectory "depth/<vehicle>" with its depth profile,
//   against the best single depth from there (core/products/depth_plan.hpp).
#include <vector>

#include "core/flow/flow_field.hpp"
#include "core/products/derived_products.hpp"
#include "core/travel_depths.hpp"
#include "core/value_function.hpp"
#include "planners/derive_products.hpp"

namespace tideplan {

// `chosen[k]`, `held[k]`: V at depth k with and without the choice of depth. `out` already holds
// the deployment maps (time_to_target of the depth-averaged plan).
// `flows[k]`: depth k's current and obstacles.
void derive_depth_products(const DeriveRequest& request, const TravelDepths& depths,
                           const std::vector<ValueFunction>& chosen, const std::vector<ValueFunction>& held,
                           const std::vector<const FlowField*>& flows, DerivedProducts& out,
                           std::vector<DeriveNote>& notes);

// L(t, x) at every departure layer, [departure][y][x], and the depth index of its minimum
// (-1 where no depth reaches); values >= 0.5 M are unreachable.
void launch_value(const TravelDepths& depths, const std::vector<ValueFunction>& by_depth, std::vector<float>& value,
                  std::vector<int>& depth);

}  // namespace tideplan
