#include "planners/mission_plan.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "planners/trajectory.hpp"

namespace tideplan {
namespace {

// When to start the survey at a site reached at `arrival`: at once (or when its window opens),
// or, where waiting is allowed, at the departure layer of the next stage that gives the
// earliest end; the same choice as the stage's boundary value (core/solver/stage_target_value.cpp).
// Greedy: the earliest start, whatever comes after.
std::optional<UtcSeconds> survey_start(const SurveySite& site, const ValueSampler& next, UtcSeconds arrival,
                                       MissionPolicy policy) {
  if (arrival > site.arrive.end + 1e-6) return std::nullopt;
  const UtcSeconds earliest = std::max(arrival, site.arrive.start);
  if (earliest > arrival && !site.may_wait) return std::nullopt;
  if (policy == MissionPolicy::greedy) return earliest;
  auto end_if = [&](UtcSeconds start) -> std::optional<double> {
    const auto v = next.value_near_front(start + site.survey_s, site.disc.x_m, site.disc.y_m);
    if (!v) return std::nullopt;
    return start + site.survey_s + *v;
  };
  std::optional<UtcSeconds> best;
  std::optional<double> best_end = end_if(earliest);
  if (best_end) best = earliest;
  if (site.may_wait)
    for (UtcSeconds d : next.value_function().departures) {
      const UtcSeconds start = d - site.survey_s;
      if (start <= earliest || start > site.arrive.end + 1e-6) continue;
      const auto e = end_if(start);
      if (e && (!best_end || *e < *best_end - 1e-6)) best_end = e, best = start;
    }
  return best;
}

}  // namespace

MissionPlan plan_mission(const std::vector<ValueSampler>& stages, const Mission& mission,
                         const CurrentSampler& current, UtcSeconds t0, double x0_m, double y0_m,
                         MissionPolicy policy, const std::vector<ValueSampler>* fastest_legs) {
  MissionPlan plan;
  plan.launch = t0;
  const auto first = stages.front().value(t0, x0_m, y0_m);
  if (!first) return plan;
  plan.expected_s = *first;
  auto lost = [&](MissionLeg leg) {
    plan.status = TrajectoryStatus::lost;
    plan.legs.push_back(std::move(leg));
    return plan;
  };
  UtcSeconds t = t0;
  double x = x0_m, y = y0_m;
  for (std::size_t k = 0; k < stages.size(); ++k) {
    const bool recovery = k + 1 == stages.size();
    const TargetDisc& disc = recovery ? mission.recovery : mission.sites[k].disc;
    MissionLeg leg;
    const bool fastest = !recovery && fastest_legs && k < fastest_legs->size() && mission.sites[k].may_wait;
    // A stage's V counts the rest of the mission from its disc; the look-ahead path prices an
    // arrival by its time alone, so it flies only the fastest legs (planners/lookahead_path.hpp).
    TrajectoryOptions options;
    options.lookahead = fastest;
    leg.path = optimal_trajectory(fastest ? (*fastest_legs)[k] : stages[k], current, disc, t, x, y, options);
    if (leg.path.status != TrajectoryStatus::reached) return lost(std::move(leg));
    const UtcSeconds arrival = leg.path.arrival;
    if (recovery) {
      const ArrivalWindow& w = mission.recovery_window;
      const bool in_time = arrival <= w.end + 1e-6 && (arrival >= w.start || mission.wait_for_recovery);
      leg.survey_start = leg.survey_end = std::max(arrival, w.start);
      leg.wait_s = leg.survey_end - arrival;
      plan.end = leg.survey_end;
      if (!in_time) return lost(std::move(leg));
      plan.status = TrajectoryStatus::reached;
      plan.legs.push_back(std::move(leg));
      return plan;
    }
    const SurveySite& site = mission.sites[k];
    const auto start = survey_start(site, stages[k + 1], arrival, policy);
    if (!start) return lost(std::move(leg));
    leg.survey_start = *start;
    leg.survey_end = *start + site.survey_s;
    leg.wait_s = *start - arrival;
    plan.legs.push_back(std::move(leg));
    // The next leg leaves from the site's centre, where its stage's value was taken.
    t = plan.legs.back().survey_end, x = site.disc.x_m, y = site.disc.y_m;
  }
  return plan;
}

}  // namespace tideplan
