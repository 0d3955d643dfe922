#pragma once
// Numerical settings of the value-function solvers, gathered in one place with named presets.
#include <string>

namespace tideplan {

enum class TerminalCondition {
  unreachable,  // V = M at the horizon outside the target: arrive before it or not at all
  hold_last,    // the current is frozen at its last value after the horizon (steady problem)
};

struct SolverSettings {
  TerminalCondition terminal = TerminalCondition::unreachable;
  // Internal time step of the semi-Lagrangian march; 0 = automatic: the largest step that
  // divides the departure step and moves the vehicle at most max_step_length_m per step.
  double internal_step_s = 0;
  double max_step_length_m = 500;
  // and, where the flow has obstacles, at most this many cells: a straight step cannot follow
  // a shore curving within it (a 500 m chord of a 1 km island passes 31 m outside it), which
  // shows on fine grids. In open water the cap only adds steps, and error: exact case 2 at
  // 201 points 0.0261 % with it (200 s steps), 0.0187 % without (300 s), docs/solver.md.
  double max_step_cells = 7;
  // Next to the target, V is also bounded by flown approaches (core/solver/target_approach.hpp)
  // from the nodes within this of the disc's edge (0: none), every this many seconds of the
  // march and at every departure.
  // 600 m: at 500 m the Sado job's V was 2-6 % long at nodes just beyond it, where no sample
  // sits ((147, 36) at 1.0 m/s, +2h10 .. +3h20; docs/solver.md, "A finer grid next to the target").
  double approach_reach_m = 600;
  double approach_every_s = 600;
  // Their integration step, in cells (the fine grid next to the target flies the main grid's
  // metres: its own half cell doubled the cost and changed no sample of the Sado job by 0.1 %).
  double approach_step_cells = 0.5;
  // Where the flown approaches run, a box round the disc is also marched on a grid this many
  // times as fine, in lockstep (core/solver/target_refinement.hpp); 1: none.
  int target_refinement = 2;
  // M; 0 = automatic: 10 x (horizon - window start), at least 1 day.
  double unreachable_s = 0;
  // Steady fast-sweeping solver: stop when a full set of 4 sweeps changes no value by more
  // than this (s), or after max_sweeps sweeps.
  double steady_tolerance_s = 1e-3;
  int steady_max_sweeps = 400;
  int threads = 0;  // 0 = OpenMP default

  static SolverSettings preset(const std::string& name);  // "fast", "default", "accurate"
};

}  // namespace tideplan
