#pragma once
// Optimal trajectories: from a departure (t0, x0), integrate dx/dt = v(t, x) + u*(t, x) with
// u* = -r grad V / |grad V| by fourth-order Runge-Kutta until the target disc is reached.
// Near land a step whose leg would cross an obstacle node is replaced by the solver's own
// dynamic-programming step (the best heading whose leg is clear), so a path never cuts a
// corner through land (docs/planners.md).
#include <string>
#include <vector>

#include "core/target.hpp"
#include "planners/current_sampler.hpp"
#include "planners/value_sampler.hpp"

namespace tideplan {

enum class TrajectoryStatus {
  reached,      // the target disc was reached
  unreachable,  // V says the target cannot be reached from this departure: no path
  lost,         // V says it can, but the integration left the grid, was blocked or ran out of time
};
const char* to_string(TrajectoryStatus s);

struct TrajectoryPoint {
  UtcSeconds time = 0;
  double x_m = 0, y_m = 0;
  double heading_deg = 0;            // vehicle heading through the water, clockwise from grid north (+y)
  double speed_over_ground_mps = 0;  // |v + u*|
  double path_length_m = 0;          // distance over ground travelled so far
};

struct Trajectory {
  TrajectoryStatus status = TrajectoryStatus::unreachable;
  UtcSeconds departure = 0;
  UtcSeconds arrival = 0;       // meaningful when reached
  double expected_time_s = 0;   // V(t0, x0); meaningful unless unreachable
  double path_length_m = 0;
  std::vector<TrajectoryPoint> points;  // first = departure, last = arrival on the disc edge
  double travel_time_s() const { return arrival - departure; }
};

struct TrajectoryOptions {
  // Distance a step may move the vehicle over ground; 0 = half a grid cell.
  double step_length_m = 0;
  bool record_points = true;
};

Trajectory optimal_trajectory(const ValueSampler& value, const CurrentSampler& current,
                              const TargetDisc& target, UtcSeconds t0, double x0_m, double y0_m,
                              const TrajectoryOptions& options = {});

}  // namespace tideplan
