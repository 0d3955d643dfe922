#pragma once
// The derive stage's decisions in one place: from the value function of every vehicle speed
// and the currents, the deployment maps and the best deployment with its optimal path, the
// isochrones, and per rendezvous plan the leader's arrival, each follower's maps and the
// trajectories of the vehicles with a chosen start (docs/planners.md).
#include <string>
#include <vector>

#include "core/flow/flow_field.hpp"
#include "core/products/derived_products.hpp"
#include "core/value_function.hpp"

namespace tideplan {

// What happened, for the stage's log: leaders that cannot reach the target are warnings.
struct DeriveNote {
  bool warning = false;
  std::string text;
};

// `by_speed` holds a value function for every speed of the request, on the flow's grid.
DerivedProducts derive_products(const DeriveRequest& request, const std::vector<ValueFunction>& by_speed,
                                const FlowField& flow, const TargetDisc& target, std::vector<DeriveNote>& notes);

}  // namespace tideplan
