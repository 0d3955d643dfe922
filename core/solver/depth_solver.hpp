#pragma once
// The value function with the travel depth as a state: V_k(t, x), the least time to the target
// from x at time t for a vehicle travelling at depth k (core/travel_depths.hpp), free to change
// depth on the way. Each depth has its own forecast current and its own obstacles (where the
// water column is too shallow for it); the target is reached at any depth.
#include <vector>

#include "core/flow/flow_field.hpp"
#include "core/travel_depths.hpp"
#include "core/solver/value_solver.hpp"

namespace tideplan {

// flows[k]: the current and obstacles at depths.depths_m[k], all on one grid with the same
// forecast times. Returns V_k for each depth, in seconds. One depth is solve_value_function, bit
// for bit. Needs a forecast with several times and the `unreachable` terminal condition
// (InputError otherwise).
// `held`: when given, also V of each depth held throughout, marched on the same internal times
// (the step of the strongest current of any depth), so that the two differ by the choice of
// depth alone and not by their steps.
std::vector<ValueFunction> solve_depth_value_functions(const std::vector<FlowField>& flows, const TravelDepths& depths,
                                                       const TargetDisc& target, double speed_mps,
                                                       const DepartureWindow& window, const SolverSettings& settings,
                                                       const ProgressFn& progress = {}, SolveReport* report = nullptr,
                                                       std::vector<ValueFunction>* held = nullptr);

}  // namespace tideplan
