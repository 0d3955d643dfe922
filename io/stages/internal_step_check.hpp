#pragma once
// A scenario's solver.internal_step against the automatic step, for each speed it solves at:
// a shorter step is not a safer one. Next to the disc each step blends V across the cliff
// there, and more steps spread the blend (Sado at 60 s: a node 50 % short; docs/solver.md,
// "Internal step"). A WARN line, naming the scenario file and both steps; the run goes on.
#include "core/flow/flow_field.hpp"
#include "core/departure_window.hpp"
#include "io/scenario/scenario.hpp"

namespace tideplan {

void warn_of_short_internal_step(const Scenario& s, const FlowField& flow, const DepartureWindow& window);

}  // namespace tideplan
