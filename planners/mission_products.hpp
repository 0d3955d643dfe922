#pragma once
// A multi-stage mission's products (docs/missions.md), from the value functions of its stages
// (core/solver/mission_solver.hpp):
// - maps over the allowed launch times: the least total mission time, the best launch time
//   and the time the mission ends, as map layers with GeoTIFFs;
// - the launch: the scenario's launch point at its best launch time, or the candidate cell of
//   least total time;
// - from it the optimal schedule (plan_mission) and, when value.nc has the greedy legs, the
//   greedy one (each leg as early as possible), each leg's path as a trajectory.
#include <vector>

#include "core/products/derived_products.hpp"
#include "core/value_function.hpp"
#include "core/flow/current_sampler.hpp"
#include "planners/derive_products.hpp"

namespace tideplan {

// Adds them to `out` (layers, trajectories, mission); `stages` first to last, `greedy_legs`
// one per site or empty.
void derive_mission_products(const DeriveRequest& request, const std::vector<ValueFunction>& stages,
                             const std::vector<ValueFunction>& greedy_legs, const CurrentSampler& current,
                             DerivedProducts& out, std::vector<DeriveNote>& notes);

}  // namespace tideplan
