#pragma once
// Energy plans' products (docs/energy.md), from the least-energy value function E (the vehicle
// choosing its speed) and the minimum-time one at the vehicle's full speed:
// - maps over the allowed departures: t*_E, the departure of least energy (ties to the earliest,
//   planners/departure_choice.hpp); E(t*_E, x) in Wh; the minimum-time plan's energy at full
//   speed, c(s_max) V(t*, x); the share saved; t*_E - t*; with a battery budget, what is left of
//   it where E fits;
// - the candidate cell of least energy, its path flown by the speed schedule
//   (planners/energy_trajectory.hpp) as the trajectory "energy/<vehicle>", and the comparison
//   with the minimum-time plan from there (core/products/energy_plan.hpp).
#include <vector>

#include "core/flow/current_sampler.hpp"
#include "core/products/derived_products.hpp"
#include "core/value_function.hpp"
#include "planners/derive_products.hpp"

namespace tideplan {

// Adds them to `out` (layers, trajectories, energy), which already holds the minimum-time
// deployment maps (deploy_time, time_to_target) of the vehicle's full speed.
// `pareto`: the least costs at more time weights (value.nc), for the plan's trade-off.
// `least_time`: the minimum-time V at the cost's top speed, when value.nc has it: its path is
// flown beside each least-cost one, and the one that uses less kept (planners/energy_trajectory.hpp).
void derive_energy_products(const DeriveRequest& request, const ValueFunction& energy,
                            const std::vector<ValueFunction>& pareto, const CurrentSampler& current,
                            const ValueFunction* least_time, DerivedProducts& out, std::vector<DeriveNote>& notes);

}  // namespace tideplan
