#pragma once
// A multi-stage mission's products (docs/missions.md): what planners/mission_products.hpp
// makes and maps.nc holds. The maps of total mission time and best launch time are map layers
// (core/products/map_layer.hpp), the legs' paths are trajectories named "<schedule>/<leg>";
// here are the schedules: per stop, when the vehicle arrives, waits and surveys.
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/clock.hpp"
#include "core/products/trajectories.hpp"

namespace tideplan {

// The plan part of the legs' trajectory names ("<plan>/<n>-<stop>"): the optimal schedule's
// and the greedy comparison's.
inline constexpr const char* kOptimalLegsPlan = "mission";
inline constexpr const char* kGreedyLegsPlan = "greedy";

// A survey site, or the recovery area as the last stop.
struct MissionStop {
  std::string name;  // the site's name; "recovery" last
  double x_m = 0, y_m = 0, radius_m = 0;
  double survey_s = 0;  // 0 at the recovery area
  // The stop's arrival window; infinite ends when there is none.
  UtcSeconds window_start = -std::numeric_limits<double>::infinity();
  UtcSeconds window_end = std::numeric_limits<double>::infinity();
  // NaN where the plan did not get this far.
  UtcSeconds arrival = NAN, survey_start = NAN, survey_end = NAN;  // = start at the recovery area
  double leg_length_m = NAN;                                         // of the leg onto this stop
  double wait_s() const { return survey_start - arrival; }
  bool window_met() const { return !std::isnan(arrival) && arrival <= window_end + 1e-6; }
};

// One way of flying the mission from a launch: "optimal" (one value function over all the
// stages) or "greedy" (each leg as early and as fast as possible, the comparison).
struct MissionSchedule {
  std::string name;
  TrajectoryStatus status = TrajectoryStatus::unreachable;
  UtcSeconds launch = 0, end = NAN;  // end: recovered, inside its window
  double launch_x_m = 0, launch_y_m = 0;
  double expected_s = NAN;  // optimal: V of the first stage at the launch, the planned total
  std::vector<MissionStop> stops;
  double total_s() const { return end - launch; }
};

// The two schedules' totals from the same launch point at one launch time; NaN where a
// schedule does not complete the mission in its windows.
struct LaunchComparison {
  UtcSeconds launch = 0;
  double optimal_s = NAN, greedy_s = NAN;
};

struct MissionProducts {
  std::vector<MissionSchedule> schedules;  // optimal first, then greedy when compared
  // With the greedy comparison: at every allowed launch time from the chosen launch point.
  std::vector<LaunchComparison> by_launch_time;
  const MissionSchedule* schedule(const std::string& name) const {
    for (const MissionSchedule& s : schedules)
      if (s.name == name) return &s;
    return nullptr;
  }
};

}  // namespace tideplan
