#pragma once
// The scenario's `ensemble:` section and `deployment.robust` (docs/ensembles.md).
#include "io/scenario/scenario.hpp"
#include "io/scenario/scenario_file.hpp"

namespace tideplan {

// Reads and validates: member counts, spreads, files, the deadline. InputError naming the key.
void read_ensemble(const ScenarioFile& f, Scenario& s);

}  // namespace tideplan
