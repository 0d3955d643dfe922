#pragma once
// The scenario's `vehicle.cost` and `vehicle.power` (docs/energy.md).
#include "io/scenario/scenario.hpp"
#include "io/scenario/scenario_file.hpp"

namespace tideplan {

// Reads and validates them into s.vehicle.energy (left empty unless vehicle.cost.energy);
// vehicle.speed_mps must be read before. InputError naming the key otherwise.
void read_energy(const ScenarioFile& f, Scenario& s);

}  // namespace tideplan
