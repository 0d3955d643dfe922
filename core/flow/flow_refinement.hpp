#pragma once
// A box of a flow field on a grid `factor` times as fine: the currents and the water clearance
// at the new nodes are the bilinear interpolant of the old ones, which is what the solver and
// the paths read between nodes anyway, so the problem is the same and only the grid that
// represents V is finer (core/solver/target_refinement.hpp).
#include "core/flow/flow_field.hpp"

namespace tideplan {

// Nodes i0..i1, j0..j1 of `flow` (inclusive, inside its grid), each cell cut into factor x factor.
FlowField refined_box(const FlowField& flow, int i0, int j0, int i1, int j1, int factor);

}  // namespace tideplan
