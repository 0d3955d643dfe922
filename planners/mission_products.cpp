#include "planners/mission_products.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "planners/best_deployment.hpp"
#include "planners/departure_choice.hpp"
#include "planners/deployment_maps.hpp"
#include "planners/mission_plan.hpp"

namespace tideplan {
namespace {

std::string fmt(const char* f, double a) {
  char buf[200];
  std::snprintf(buf, sizeof buf, f, a);
  return buf;
}

std::vector<MapLayer> mission_layers(const DeploymentMaps& m) {
  using enum LayerValues;
  auto layer = [](std::string name, std::string long_name, std::string units, LayerValues kind, std::string title,
                  const auto& values) {
    MapLayer l{std::move(name), std::move(long_name), std::move(units), kind, std::move(title), LayerRamp::sequential, {}};
    l.values.assign(values.begin(), values.end());
    return l;
  };
  return {
      layer("mission_launch_time", "best launch time of the whole mission (least total mission time)", "", utc_time,
            "best mission launch time", m.deploy_time),
      layer("mission_time", "least total mission time from the best launch time: legs, waits and surveys", "s", quantity,
            "total mission time", m.time_to_target_s),
      layer("mission_end_time", "time the mission ends, recovered inside its window", "", utc_time,
            "mission end (recovery) time", m.arrival_time),
  };
}

// The best launch time at a given point: the allowed layer of least V, as t*(x) on the maps.
BestDeparture best_launch_at(const ValueSampler& first, const DeriveRequest& request, double x, double y) {
  const ValueFunction& v = first.value_function();
  std::vector<float> at(v.departures.size(), static_cast<float>(v.unreachable_s));
  for (std::size_t k = 0; k < at.size(); ++k)
    if (const auto value = first.value(v.departures[k], x, y)) at[k] = static_cast<float>(*value);
  const DepartureChoice choice(v.departures, request.allowed, v.horizon_end);
  return choice.best(at.data(), 1, 0.5 * v.unreachable_s);
}

MissionSchedule schedule_of(const std::string& name, const MissionPlan& plan, const MissionRequest& r, double x0,
                            double y0) {
  MissionSchedule s;
  s.name = name;
  s.status = plan.status;
  s.launch = plan.launch;
  s.launch_x_m = x0;
  s.launch_y_m = y0;
  if (plan.status == TrajectoryStatus::reached) s.end = plan.end;
  if (name == "optimal" && plan.status != TrajectoryStatus::unreachable) s.expected_s = plan.expected_s;
  const Mission& m = r.mission;
  for (std::size_t k = 0; k <= m.sites.size(); ++k) {
    const bool recovery = k == m.sites.size();
    MissionStop stop;
    stop.name = recovery ? "recovery" : r.site_names[k];
    const TargetDisc& d = recovery ? m.recovery : m.sites[k].disc;
    stop.x_m = d.x_m, stop.y_m = d.y_m, stop.radius_m = d.radius_m;
    stop.survey_s = recovery ? 0 : m.sites[k].survey_s;
    const ArrivalWindow& w = recovery ? m.recovery_window : m.sites[k].arrive;
    stop.window_start = w.start, stop.window_end = w.end;
    if (k < plan.legs.size() && plan.legs[k].path.status == TrajectoryStatus::reached) {
      const MissionLeg& leg = plan.legs[k];
      stop.arrival = leg.path.arrival;
      stop.leg_length_m = leg.path.path_length_m;
      if (k + 1 < plan.legs.size() || plan.status == TrajectoryStatus::reached)
        stop.survey_start = leg.survey_start, stop.survey_end = leg.survey_end;
    }
    s.stops.push_back(stop);
  }
  return s;
}

void add_legs(const std::string& schedule, const MissionPlan& plan, const MissionRequest& r, double speed,
              DerivedProducts& out) {
  for (std::size_t k = 0; k < plan.legs.size(); ++k) {
    NamedTrajectory t;
    const bool recovery = k == r.mission.sites.size();
    t.name = schedule + "/" + std::to_string(k + 1) + "-" + (recovery ? std::string("recovery") : r.site_names[k]);
    t.speed_mps = speed;
    t.mismatch_s = NAN;
    t.path = plan.legs[k].path;
    out.trajectories.push_back(std::move(t));
  }
}

// Both schedules flown from (x0, y0) at every allowed launch time `step_s` apart.
std::vector<LaunchComparison> compare_by_launch_time(const std::vector<ValueSampler>& optimal,
                                                     const std::vector<ValueSampler>& greedy, const Mission& mission,
                                                     const CurrentSampler& current, const DeriveRequest& request,
                                                     double step_s, double x0, double y0) {
  auto allowed = [&](UtcSeconds t) {
    if (request.allowed.empty()) return true;
    for (const auto& [a, b] : request.allowed)
      if (t >= a - 1e-6 && t <= b + 1e-6) return true;
    return false;
  };
  std::vector<LaunchComparison> out;
  const std::vector<UtcSeconds>& layers = optimal.front().value_function().departures;
  for (const UtcSeconds t : layers) {
    // At the scenario's departure step: the stages' finer layers would only repeat the curve.
    const double steps = (t - layers.front()) / step_s;
    if (!allowed(t) || std::fabs(steps - std::round(steps)) > 1e-6) continue;
    LaunchComparison c;
    c.launch = t;
    const MissionPlan o = plan_mission(optimal, mission, current, t, x0, y0, MissionPolicy::optimal, &greedy);
    const MissionPlan g = plan_mission(greedy, mission, current, t, x0, y0, MissionPolicy::greedy);
    if (o.status == TrajectoryStatus::reached) c.optimal_s = o.total_s();
    if (g.status == TrajectoryStatus::reached) c.greedy_s = g.total_s();
    out.push_back(c);
  }
  return out;
}

std::string outcome(const MissionSchedule& s) {
  if (s.status == TrajectoryStatus::reached)
    return "ends " + format_iso8601(s.end) + ", total " + format_duration(s.total_s());
  return std::string(to_string(s.status)) + " (did not complete every stop in its window)";
}

}  // namespace

void derive_mission_products(const DeriveRequest& request, const std::vector<ValueFunction>& stages,
                             const std::vector<ValueFunction>& greedy_legs, const CurrentSampler& current,
                             DerivedProducts& out, std::vector<DeriveNote>& notes) {
  const MissionRequest& r = *request.mission;
  std::vector<ValueSampler> optimal;
  for (const ValueFunction& v : stages) optimal.emplace_back(v);
  const TargetDisc& first_disc = r.mission.sites.empty() ? r.mission.recovery : r.mission.sites.front().disc;

  DeploymentOptions opt;
  opt.allowed = request.allowed;
  opt.threads = request.threads;
  opt.velocity_gain = false;  // a gain over legs, waits and surveys together means nothing
  const DeploymentMaps maps = deployment_maps(optimal.front(), current, first_disc, opt);
  for (MapLayer& l : mission_layers(maps)) out.layers.push_back(std::move(l));
  notes.push_back({false, "mission: " + std::to_string(maps.reachable_cells) + " cells can complete it"});

  UtcSeconds t0 = 0;
  double x0 = 0, y0 = 0;
  if (r.launch) {
    const BestDeparture b = best_launch_at(optimal.front(), request, r.launch->x_m, r.launch->y_m);
    if (!b.found) {
      notes.push_back({true, "mission: the launch point cannot complete the mission in the allowed launches: no plan"});
      out.mission = MissionProducts{};
      return;
    }
    t0 = b.time, x0 = r.launch->x_m, y0 = r.launch->y_m;
  } else if (const auto best = best_deployment(maps, first_disc, request.candidate)) {
    t0 = best->departure, x0 = best->x_m, y0 = best->y_m;
  } else {
    notes.push_back({true, "mission: no candidate cell can complete the mission in the allowed launches: no plan"});
    out.mission = MissionProducts{};
    return;
  }

  // The greedy legs: the comparison's, and the fastest way onto a site that allows waiting.
  std::vector<ValueSampler> greedy;
  for (const ValueFunction& v : greedy_legs) greedy.emplace_back(v);
  const std::vector<ValueSampler>* fastest = greedy.empty() ? nullptr : &greedy;

  MissionProducts products;
  const MissionPlan plan = plan_mission(optimal, r.mission, current, t0, x0, y0, MissionPolicy::optimal, fastest);
  products.schedules.push_back(schedule_of("optimal", plan, r, x0, y0));
  add_legs(kOptimalLegsPlan, plan, r, request.speed_mps, out);
  notes.push_back({plan.status != TrajectoryStatus::reached,
                   "mission: launch " + format_iso8601(t0) + fmt(" at (%.0f", x0) + fmt(", %.0f) m, ", y0) +
                       outcome(products.schedules.back()) + fmt("; V planned %.0f s", plan.expected_s)});
  if (r.greedy && !greedy_legs.empty()) {
    greedy.emplace_back(stages.back());  // the recovery leg is a least-time problem already
    const MissionPlan g = plan_mission(greedy, r.mission, current, t0, x0, y0, MissionPolicy::greedy);
    products.schedules.push_back(schedule_of("greedy", g, r, x0, y0));
    add_legs(kGreedyLegsPlan, g, r, request.speed_mps, out);
    std::string text = "mission, greedy from the same launch: " + outcome(products.schedules.back());
    if (g.status == TrajectoryStatus::reached && plan.status == TrajectoryStatus::reached)
      text += fmt("; optimal minus greedy %+.0f s", plan.end - g.end) +
              (std::fabs(plan.end - g.end) <= 0.005 * plan.total_s() ? " (equal within the plans' 0.5 %)" : "");
    notes.push_back({false, text});
    products.by_launch_time = compare_by_launch_time(optimal, greedy, r.mission, current, request, r.launch_step_s, x0, y0);
    const LaunchComparison* most = nullptr;
    std::size_t only_optimal = 0;
    for (const LaunchComparison& c : products.by_launch_time) {
      only_optimal += !std::isnan(c.optimal_s) && std::isnan(c.greedy_s);
      if (!std::isnan(c.optimal_s) && !std::isnan(c.greedy_s) &&
          (!most || c.greedy_s - c.optimal_s > most->greedy_s - most->optimal_s))
        most = &c;
    }
    std::string sweep = "mission, every launch time from the same point: ";
    if (most) sweep += "the optimal plan gains most leaving at " + format_iso8601(most->launch) +
                       fmt(", %.0f s", most->greedy_s - most->optimal_s);
    sweep += "; " + std::to_string(only_optimal) + " launch times only the optimal plan completes in its windows";
    notes.push_back({false, sweep});
  }
  out.mission = std::move(products);
}

}  // namespace tideplan
