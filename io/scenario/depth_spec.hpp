#pragma once
// The scenario's vehicle.depths_m, vehicle.vertical_speed_mps and vehicle.bottom_clearance_m
// (docs/depth.md).
#include "io/scenario/scenario.hpp"
#include "io/scenario/scenario_file.hpp"

namespace tideplan {

// Reads and validates them into s.vehicle.depth (left empty with fewer than two depths: one
// depth is forecast.current_layer's job). InputError naming the key otherwise.
void read_depth(const ScenarioFile& f, Scenario& s);

}  // namespace tideplan
