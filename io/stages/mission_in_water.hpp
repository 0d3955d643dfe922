#pragma once
// The scenario's mission (io/scenario/mission_spec.hpp) in the plane of a flow field, checked
// against what only the forecast knows: each site's centre in the grid and in water at every
// forecast time, its radius at least one cell (a smaller disc holds no node and is never
// reached), and every arrival window inside the mission's span, from the departure window's
// start to its horizon. InputError naming the scenario file and key otherwise.
#include "core/departure_window.hpp"
#include "core/flow/flow_field.hpp"
#include "core/solver/mission_solver.hpp"
#include "io/scenario/scenario.hpp"

namespace tideplan {

// `recovery`: the scenario's target disc (target_in_water).
Mission mission_in_water(const Scenario& s, const FlowField& flow, const DepartureWindow& window,
                         const TargetDisc& recovery);

}  // namespace tideplan
