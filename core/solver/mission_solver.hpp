#pragma once
// A multi-stage mission as one value function (docs/solver.md, "Multi-stage missions"):
// launch -> site 1 (survey) -> ... -> site n (survey) -> recovery area, the stages solved
// last to first. The recovery stage is a least-time problem whose disc has the value
//   g_R(t) = 0 inside the recovery window, the wait until it opens before (when waiting there
//            is allowed), unreachable after it;
// stage k's disc has g_k(t) = survey_k + V_{k+1}(t + survey_k, site_k) (with the wait for
// its own arrival window and, with may_wait, for a better time to start the survey:
// core/solver/stage_target_value.hpp). V of the first stage is then the least total mission
// time from leaving x at t, and everything derived from a single leg's V (t*, maps,
// trajectories) applies to the whole mission.
#include <limits>
#include <vector>

#include "core/solver/value_solver.hpp"

namespace tideplan {

// Arrivals allowed in [start, end] (UTC seconds); the default allows any.
struct ArrivalWindow {
  UtcSeconds start = -std::numeric_limits<double>::infinity();
  UtcSeconds end = std::numeric_limits<double>::infinity();
};

struct SurveySite {
  TargetDisc disc;
  double survey_s = 0;
  bool may_wait = false;  // may start the survey later than it arrives
  ArrivalWindow arrive;   // an early arrival waits for the window only when may_wait
};

struct Mission {
  std::vector<SurveySite> sites;  // in the order they are visited
  TargetDisc recovery;
  ArrivalWindow recovery_window;
  bool wait_for_recovery = true;  // an early arrival waits for the window to open
};

// The departures of the stages after the first: every `launch.step_s` from the launch window's
// start to the mission's horizon (launch.horizon_end), which they all share.
DepartureWindow later_stage_window(const DepartureWindow& launch);

// V of every stage, first (from the launch to site 1, or to the recovery area when there are
// no sites) to last (to the recovery area); the first on the launch window, the others on
// later_stage_window(launch). `progress` runs from 0 to 1 over all stages.
std::vector<ValueFunction> solve_mission(const FlowField& flow, const Mission& mission, double speed_mps,
                                         const DepartureWindow& launch, const SolverSettings& settings,
                                         const ProgressFn& progress = {});

// The value on the recovery disc, g_R above; M: the unreachable value.
TargetValue recovery_value(const ArrivalWindow& window, bool may_wait, double M);

// g restricted to arrivals inside `window`: M after it; before it, the wait until it opens
// plus g at its start when `may_wait`, M otherwise.
TargetValue within_arrival_window(TargetValue g, const ArrivalWindow& window, bool may_wait, double M);

}  // namespace tideplan
