#pragma once
// The scenario's target disc in the plane of a flow field, refused (InputError naming the
// scenario file and key 'target') when its centre lies outside the grid or on an obstacle at
// any forecast time. Regrid checks it so that flow.nc is never written for a target on land;
// solve checks it again on the flow.nc it reads.
#include <string>

#include "core/flow/flow_field.hpp"
#include "core/target.hpp"
#include "io/scenario/scenario.hpp"

namespace tideplan {

TargetDisc target_in_water(const Scenario& s, const FlowField& flow);

// The same check for any disc of the scenario (a mission's survey sites), named by `key`.
TargetDisc disc_in_water(const Scenario& s, const FlowField& flow, const Place& centre, double radius_m,
                         const std::string& key);

}  // namespace tideplan
