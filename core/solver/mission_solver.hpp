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
#include <vector>

#include "core/mission.hpp"
#include "core/solver/value_solver.hpp"

namespace tideplan {

// The stages' departures, finer than the launch window's: a stage's deadline (the last
// departure from which the rest of the mission still makes its windows) is only as sharp as
// its departure layers, since between the last layer that makes it and the first that does not
// the stage's boundary value is unreachable; with the launch window's 10 min every window of
// the mission would lose up to 10 min. The step divides the launch step (its departures stay
// among the stages') and is a multiple of the solver's internal step for the launch window
// (`internal_step_s`, value_solver.hpp), which a finer one would shorten: the coarsest such
// step of at most kMissionStepS, or the internal step when it is longer.
inline constexpr double kMissionStepS = 150;
double mission_step_s(const DepartureWindow& launch, double internal_step_s);
// The first stage's: the launch window's span every `step_s`.
DepartureWindow mission_launch_window(const DepartureWindow& launch, double step_s);
// The later stages': from the launch window's start to the mission's horizon
// (launch.horizon_end), which they all share, every `step_s`.
DepartureWindow later_stage_window(const DepartureWindow& launch, double step_s);

// V of every stage, first (from the launch to site 1, or to the recovery area when there are
// no sites) to last (to the recovery area); the first on mission_launch_window, the others on
// later_stage_window, every mission_step_s. `progress` runs from 0 to 1 over all stages.
std::vector<ValueFunction> solve_mission(const FlowField& flow, const Mission& mission, double speed_mps,
                                         const DepartureWindow& launch, const SolverSettings& settings,
                                         const ProgressFn& progress = {});

// The comparison for a mission planned leg by leg, each as early and as fast as possible: for
// every site, the least time to reach it (no survey, no later stage in its value), on the
// windows of solve_mission's stages. The recovery leg
// of that plan is solve_mission's last stage, a least-time problem already.
std::vector<ValueFunction> solve_greedy_legs(const FlowField& flow, const Mission& mission, double speed_mps,
                                             const DepartureWindow& launch, const SolverSettings& settings,
                                             const ProgressFn& progress = {});

// The value on the recovery disc, g_R above; M: the unreachable value.
TargetValue recovery_value(const ArrivalWindow& window, bool may_wait, double M);

// g restricted to arrivals inside `window`: M after it; before it, the wait until it opens
// plus g at its start when `may_wait`, M otherwise.
TargetValue within_arrival_window(TargetValue g, const ArrivalWindow& window, bool may_wait, double M);

}  // namespace tideplan
