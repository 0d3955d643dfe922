#pragma once
// The plan of a multi-stage mission from a launch (t0, x0): each leg flown by the feedback law
// of its own stage's V (core/solver/mission_solver.hpp), the survey at each site started when
// the rest of the mission is best served (at arrival, or later where the site allows waiting
// and waiting pays), the wait for the recovery window at the end (docs/planners.md).
#include <string>
#include <vector>

#include "core/products/trajectories.hpp"
#include "core/solver/mission_solver.hpp"
#include "core/flow/current_sampler.hpp"
#include "planners/value_sampler.hpp"

namespace tideplan {

struct MissionLeg {
  Trajectory path;               // from the launch or the previous site's centre onto this disc
  double wait_s = 0;             // from arrival to the survey's start (or to the recovery window)
  UtcSeconds survey_start = 0;   // sites only; = survey_end at the recovery area
  UtcSeconds survey_end = 0;
};

struct MissionPlan {
  TrajectoryStatus status = TrajectoryStatus::unreachable;
  UtcSeconds launch = 0, end = 0;  // end: recovered (inside its window)
  double expected_s = 0;           // V of the first stage at the launch: the planned total (optimal)
  std::vector<MissionLeg> legs;    // one per site, then the recovery leg
  double total_s() const { return end - launch; }
};

enum class MissionPolicy {
  optimal,  // `stages` are solve_mission's: each leg serves the rest of the mission
  greedy,   // `stages` are solve_greedy_legs' then the recovery stage: each leg as early as
            // possible, each survey started on arrival (or when its window opens)
};

// `stages`: samplers of the value functions of `policy`, built once for all the plans made
// from them (a sampler's gradients cost a pass over every layer). `fastest_legs` (optional,
// optimal policy): each site's least-time leg (solve_greedy_legs). With them the leg onto a
// site that allows waiting is flown as fast as possible and the vehicle waits there: as good
// as the stage's own path (an earlier arrival at such a site can always wait for the best
// start), and what an operator would rather do than dawdle on the way, which the stage's V,
// indifferent to when the vehicle arrives before that start, may steer.
MissionPlan plan_mission(const std::vector<ValueSampler>& stages, const Mission& mission,
                         const CurrentSampler& current, UtcSeconds t0, double x0_m, double y0_m,
                         MissionPolicy policy = MissionPolicy::optimal,
                         const std::vector<ValueSampler>* fastest_legs = nullptr);

}  // namespace tideplan
