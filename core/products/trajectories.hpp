#pragma once
// Trajectories as products: the points of a vehicle's path with its outcome, as the
// trajectory planner (planners/trajectory.hpp) makes them and the artefacts and exports write
// them.
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "core/clock.hpp"

namespace tideplan {

enum class TrajectoryStatus {
  reached,      // the target disc was reached
  unreachable,  // V says the target cannot be reached from this departure: no path
  lost,         // V says it can, but the integration left the grid, was blocked or ran out of time
};
inline const char* to_string(TrajectoryStatus s) {
  switch (s) {
    case TrajectoryStatus::reached: return "reached";
    case TrajectoryStatus::unreachable: return "unreachable";
    case TrajectoryStatus::lost: return "lost";
  }
  return "?";
}

// The heading of direction (ex, ey) as TrajectoryPoint holds it: degrees clockwise from grid
// north (+y), in [0, 360).
inline double compass_heading_deg(double ex, double ey) {
  const double d = std::atan2(ex, ey) * 180.0 / std::numbers::pi;
  return d < 0 ? d + 360.0 : d;
}

struct TrajectoryPoint {
  UtcSeconds time = 0;
  double x_m = 0, y_m = 0;
  double heading_deg = 0;            // vehicle heading through the water, clockwise from grid north (+y)
  double speed_over_ground_mps = 0;  // |v + u*|
  double path_length_m = 0;          // distance over ground travelled so far
  // Of a vehicle choosing its speed (energy plans, docs/energy.md): its speed through the water
  // from this point and the energy used so far, J; NaN for a vehicle at constant speed.
  double speed_through_water_mps = std::numeric_limits<double>::quiet_NaN();
  double energy_used_j = std::numeric_limits<double>::quiet_NaN();
  // Of a vehicle choosing its travel depth (docs/depth.md): the depth held from this point, m
  // below the surface; NaN otherwise.
  double depth_m = std::numeric_limits<double>::quiet_NaN();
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

enum class TrajectoryRole { leader = 0, follower = 1 };

// A trajectory of a plan: the best deployment's ("deployment/<vehicle>") or a rendezvous
// vehicle's ("<plan>/<vehicle>").
struct NamedTrajectory {
  std::string name;
  int plan_index = -1;
  TrajectoryRole role = TrajectoryRole::leader;
  double speed_mps = 1;
  double mismatch_s = 0;  // arrival minus the leader's; NaN for the leader or when unknown
  Trajectory path;
};

}  // namespace tideplan
