#pragma once
// The scenario's `mission:` section (docs/missions.md).
#include "io/scenario/scenario.hpp"
#include "io/scenario/scenario_file.hpp"

namespace tideplan {

// Reads and validates what can be checked without a forecast: keys, names, durations, radii,
// the order of each window's times. InputError naming the key otherwise.
void read_mission(const ScenarioFile& f, Scenario& s);

}  // namespace tideplan
