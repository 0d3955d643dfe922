#include "planners/ensemble_products.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/time_bracket.hpp"
#include "core/flow/current_sampler.hpp"
#include "planners/departure_choice.hpp"
#include "planners/trajectory.hpp"
#include "planners/value_sampler.hpp"

namespace tideplan {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr float kNaNf = std::numeric_limits<float>::quiet_NaN();
// The step of a plan flown by its headings: short against a cell crossed in 100 s.
constexpr double kHeadingStepS = 5;

// A [departure][cell] field at time t in cell p, linear between departure layers; NaN where
// either layer is NaN or t lies outside them.
double at_time(const std::vector<float>& f, const std::vector<UtcSeconds>& layers, std::size_t n, std::size_t p,
               UtcSeconds t) {
  if (!(t >= layers.front() && t <= layers.back())) return kNaN;
  const TimeBracket b = bracket_time(layers, t);
  if (b.w1 == 0) return f[b.k0 * n + p];  // on a layer: its value, even beside a NaN one
  return (1 - b.w1) * f[b.k0 * n + p] + b.w1 * f[b.k1 * n + p];
}

MapLayer layer(const char* name, const char* long_name, const char* units, LayerValues kind, const char* title,
               LayerRamp ramp, std::vector<double> values) {
  return {name, long_name, units, kind, title, ramp, std::move(values)};
}

const NamedTrajectory* find_path(const DerivedProducts& out, const std::string& name) {
  for (const NamedTrajectory& t : out.trajectories)
    if (t.name == name) return &t;
  return nullptr;
}

// Time to target from each member's value function of one speed; NaN where it has none or
// cannot arrive.
std::vector<double> member_times(const std::vector<EnsembleMember>& members, std::vector<ValueSamplers>& samplers,
                                 double speed, UtcSeconds t, double x, double y) {
  std::vector<double> out;
  for (std::size_t m = 0; m < members.size(); ++m) {
    const auto V = value_function_for_speed(*members[m].by_speed, speed) ? samplers[m].at(speed).value(t, x, y)
                                                                         : std::nullopt;
    out.push_back(V ? *V : kNaN);
  }
  return out;
}

}  // namespace

EnsembleValueStatistics value_statistics(const std::vector<const ValueFunction*>& members,
                                         std::optional<UtcSeconds> deadline) {
  const ValueFunction& first = *members.front();
  EnsembleValueStatistics s;
  s.grid = first.grid;
  s.departures = first.departures;
  s.members = static_cast<int>(members.size());
  s.deadline = deadline;
  const std::size_t size = first.seconds.size(), n = first.grid.size();
  for (auto* f : {&s.mean_s, &s.spread_s, &s.p90_s, &s.worst_s, &s.arrive_probability}) f->assign(size, kNaNf);
  if (deadline) s.deadline_probability.assign(size, kNaNf);
  const std::size_t count = members.size();
  const std::size_t rank90 = static_cast<std::size_t>(std::ceil(0.9 * static_cast<double>(count)));  // nearest rank
#pragma omp parallel
  {
    std::vector<double> v(count);
#pragma omp for schedule(static)
    for (std::size_t q = 0; q < size; ++q) {
      std::size_t reach = 0, by_deadline = 0;
      const UtcSeconds t = s.departures[q / n];
      for (std::size_t m = 0; m < count; ++m) {
        const float x = members[m]->seconds[q];
        const bool ok = members[m]->reachable(x);
        v[m] = ok ? x : std::numeric_limits<double>::infinity();
        reach += ok;
        by_deadline += ok && deadline && t + x <= *deadline;
      }
      s.arrive_probability[q] = static_cast<float>(static_cast<double>(reach) / count);
      if (deadline) s.deadline_probability[q] = static_cast<float>(static_cast<double>(by_deadline) / count);
      std::sort(v.begin(), v.end());
      if (std::isfinite(v[rank90 - 1])) s.p90_s[q] = static_cast<float>(v[rank90 - 1]);
      if (reach < count) continue;
      double sum = 0;
      for (double x : v) sum += x;
      const double mean = sum / count;
      double var = 0;
      for (double x : v) var += (x - mean) * (x - mean);
      s.mean_s[q] = static_cast<float>(mean);
      s.spread_s[q] = static_cast<float>(std::sqrt(var / count));
      s.worst_s[q] = static_cast<float>(v.back());
    }
  }
  return s;
}

const std::vector<float>& statistic_values(const EnsembleValueStatistics& s, MemberStatistic statistic) {
  switch (statistic) {
    case MemberStatistic::p90: return s.p90_s;
    case MemberStatistic::worst: return s.worst_s;
    case MemberStatistic::mean: break;
  }
  return s.mean_s;
}

double fly_plan_headings(const Trajectory& plan, const FlowField& flow, const TargetDisc& target, double speed_mps,
                         UtcSeconds horizon_end) {
  if (plan.points.size() < 2) return kNaN;
  const CurrentSampler current(flow);
  double x = plan.points.front().x_m, y = plan.points.front().y_m;
  UtcSeconds t = plan.departure;
  std::size_t seg = 0;
  // The vehicle's course through the water at (t, x, y): the plan's heading of the segment
  // under way, or, after the plan's arrival, straight for the target's centre.
  const auto heading = [&](UtcSeconds at, double px, double py, double& ex, double& ey) {
    while (seg + 1 < plan.points.size() && plan.points[seg + 1].time <= at) ++seg;
    if (seg + 1 < plan.points.size()) {
      const double h = plan.points[seg].heading_deg * std::numbers::pi / 180;
      ex = std::sin(h), ey = std::cos(h);  // clockwise from grid north
      return;
    }
    const double dx = target.x_m - px, dy = target.y_m - py, d = std::hypot(dx, dy);
    ex = d > 0 ? dx / d : 0, ey = d > 0 ? dy / d : 0;
  };
  while (t < horizon_end) {
    if (target.contains(x, y)) return t - plan.departure;
    double u, v, ex, ey;
    if (!current.current(t, x, y, u, v)) return kNaN;
    heading(t, x, y, ex, ey);
    // Midpoint (RK2) step.
    const double mx = x + 0.5 * kHeadingStepS * (u + speed_mps * ex), my = y + 0.5 * kHeadingStepS * (v + speed_mps * ey);
    if (!current.current(t + 0.5 * kHeadingStepS, mx, my, u, v)) return kNaN;
    heading(t + 0.5 * kHeadingStepS, mx, my, ex, ey);
    const double nx = x + kHeadingStepS * (u + speed_mps * ex), ny = y + kHeadingStepS * (v + speed_mps * ey);
    if (!current.leg_is_clear(t + kHeadingStepS, x, y, nx, ny)) return kNaN;  // aground
    if (target.contains(nx, ny)) {
      // The entry within the step, by bisection on the straight leg.
      double lo = 0, hi = 1;
      for (int k = 0; k < 30; ++k) {
        const double mid = 0.5 * (lo + hi);
        (target.contains(x + mid * (nx - x), y + mid * (ny - y)) ? hi : lo) = mid;
      }
      return t + hi * kHeadingStepS - plan.departure;
    }
    x = nx, y = ny, t += kHeadingStepS;
  }
  return kNaN;
}

EnsembleValueStatistics derive_ensemble_products(const DeriveRequest& request, const ValueFunction& central,
                                                 const TargetDisc& target, const std::vector<EnsembleMember>& members,
                                                 MemberStatistic statistic, std::optional<UtcSeconds> deadline,
                                                 DerivedProducts& out) {
  std::vector<const ValueFunction*> main;
  for (const EnsembleMember& m : members) main.push_back(value_function_for_speed(*m.by_speed, request.speed_mps));
  EnsembleValueStatistics stats = value_statistics(main, deadline);
  const std::size_t n = central.grid.size();
  const std::vector<UtcSeconds>& layers = central.departures;

  // The robust deployment: the departure of least statistic, by the rules of t* (ties, the
  // front at the horizon, the allowed departures), on the statistic with the unreachable
  // value where it cannot arrive.
  std::vector<float> chosen = statistic_values(stats, statistic);
  for (float& v : chosen)
    if (std::isnan(v)) v = static_cast<float>(central.unreachable_s);
  const DepartureChoice choice(layers, request.allowed, central.horizon_end);
  const double limit = 0.5 * central.unreachable_s;
  std::vector<double> robust_t(n, kNaN), robust_v(n, kNaN), robust_p(n, kNaN), robust_mean(n, kNaN),
      robust_spread(n, kNaN), robust_deadline(n, kNaN), excess(n, kNaN), central_p(n, kNaN);
  const MapLayer* central_t = find_layer(out.layers, "deploy_time");
#pragma omp parallel for schedule(static)
  for (std::size_t p = 0; p < n; ++p) {
    const BestDeparture b = choice.best(&chosen[p], n, limit);
    if (b.found) {
      robust_t[p] = b.time;
      robust_v[p] = static_cast<float>(b.value_s);  // stored as the deterministic V(t*, x) is
      robust_p[p] = at_time(stats.arrive_probability, layers, n, p, b.time);
      robust_mean[p] = at_time(stats.mean_s, layers, n, p, b.time);
      robust_spread[p] = at_time(stats.spread_s, layers, n, p, b.time);
      if (deadline) robust_deadline[p] = at_time(stats.deadline_probability, layers, n, p, b.time);
    }
    // Where the central plan is fragile: leaving at the central t*, how much longer the
    // 90th-percentile member takes than the central forecast promises, and how many arrive.
    if (central_t && std::isfinite(central_t->values[p])) {
      central_p[p] = at_time(stats.arrive_probability, layers, n, p, central_t->values[p]);
      excess[p] = at_time(stats.p90_s, layers, n, p, central_t->values[p]) -
                  at_time(central.seconds, layers, n, p, central_t->values[p]);  // both linear in time
    }
  }
  const std::string stat = statistic_name(statistic);
  out.layers.push_back(layer("robust_deploy_time", "robust best departure: least statistic of V over the members",
                             "", LayerValues::utc_time, "robust t*: best departure over the ensemble",
                             LayerRamp::sequential, std::move(robust_t)));
  out.layers.push_back(layer("robust_time_to_target", "the statistic of V over the members at the robust departure",
                             "s", LayerValues::quantity, "robust time to target (statistic over members)",
                             LayerRamp::sequential, std::move(robust_v)));
  out.layers.push_back(layer("robust_arrive_probability", "fraction of members that arrive, leaving at the robust departure",
                             "1", LayerValues::quantity, "probability of arriving (robust departure)",
                             LayerRamp::sequential, std::move(robust_p)));
  out.layers.push_back(layer("ensemble_mean", "mean of V over the members at the robust departure", "s",
                             LayerValues::quantity, "mean time to target over members", LayerRamp::sequential,
                             std::move(robust_mean)));
  out.layers.push_back(layer("ensemble_spread", "standard deviation of V over the members at the robust departure", "s",
                             LayerValues::quantity, "spread of time to target over members", LayerRamp::sequential,
                             std::move(robust_spread)));
  if (deadline)
    out.layers.push_back(layer("deadline_probability",
                               "fraction of members arriving by the deadline, leaving at the robust departure", "1",
                               LayerValues::quantity, "probability of arriving by the deadline", LayerRamp::sequential,
                               std::move(robust_deadline)));
  out.layers.push_back(layer("central_plan_excess",
                             "90th-percentile member's V minus the central forecast's, leaving at the central t* (both linear between departures)", "s",
                             LayerValues::quantity, "fragility: p90 member's extra time at the central t*",
                             LayerRamp::diverging, std::move(excess)));
  out.layers.push_back(layer("central_plan_arrive_probability",
                             "fraction of members that arrive, leaving at the central t*", "1", LayerValues::quantity,
                             "probability of arriving (central t*)", LayerRamp::sequential, std::move(central_p)));

  // The members' samplers, made once per speed they are asked for.
  std::vector<ValueSamplers> samplers;
  for (const EnsembleMember& m : members) samplers.emplace_back(*m.by_speed);
  EnsembleSummary summary;
  summary.members = static_cast<int>(members.size());
  summary.statistic = statistic;
  summary.deadline = deadline;
  if (const NamedTrajectory* best = find_path(out, "deployment/" + request.vehicle_name);
      best && out.best && best->path.status == TrajectoryStatus::reached) {
    PlanUnderMembers plan;
    plan.x_m = out.best->x_m, plan.y_m = out.best->y_m;
    plan.departure = out.best->departure;
    plan.central_time_s = out.best->time_to_target_s;
    const std::size_t cell = central.grid.index(out.best->i, out.best->j);
    const MapLayer* robust_at = find_layer(out.layers, "robust_deploy_time");
    const MapLayer* robust_value = find_layer(out.layers, "robust_time_to_target");
    plan.robust_departure = robust_at->values[cell];
    plan.robust_time_s = robust_value->values[cell];
    plan.own_feedback_s.assign(members.size(), kNaN);
    plan.plan_headings_s.assign(members.size(), kNaN);
#pragma omp parallel for schedule(dynamic, 1)
    for (std::size_t m = 0; m < members.size(); ++m) {
      const CurrentSampler current(*members[m].flow);
      const Trajectory own = optimal_trajectory(samplers[m].at(request.speed_mps), current, target, plan.departure, plan.x_m, plan.y_m,
                                                {0, false});
      if (own.status == TrajectoryStatus::reached) plan.own_feedback_s[m] = own.travel_time_s();
      plan.plan_headings_s[m] =
          fly_plan_headings(best->path, *members[m].flow, target, request.speed_mps, central.horizon_end);
    }
    summary.plan = std::move(plan);
  }
  for (std::size_t k = 0; k < request.rendezvous.size(); ++k) {
    const RendezvousRequest& r = request.rendezvous[k];
    for (const FollowerRequest& fo : r.followers) {
      const NamedTrajectory* path = fo.start ? find_path(out, r.name + "/" + fo.name) : nullptr;
      if (!path) continue;
      RendezvousOdds odds;
      odds.plan = r.name;
      odds.follower = fo.name;
      odds.band_s = r.band_s;
      const UtcSeconds t2 = path->path.departure;
      const auto lead =
          member_times(members, samplers, r.leader_speed_mps, r.leader_departure, r.leader_start.x_m, r.leader_start.y_m);
      const auto follow = member_times(members, samplers, fo.speed_mps, t2, fo.start->x_m, fo.start->y_m);
      int within = 0;
      for (std::size_t m = 0; m < members.size(); ++m) {
        const double d = (t2 + follow[m]) - (r.leader_departure + lead[m]);
        odds.mismatch_s.push_back(d);
        odds.members += value_function_for_speed(*members[m].by_speed, fo.speed_mps) != nullptr &&
                        value_function_for_speed(*members[m].by_speed, r.leader_speed_mps) != nullptr;
        within += std::fabs(d) <= r.band_s;
      }
      odds.probability = odds.members > 0 ? static_cast<double>(within) / odds.members : kNaN;
      summary.rendezvous.push_back(std::move(odds));
    }
  }
  out.ensemble = std::move(summary);
  return stats;
}

}  // namespace tideplan
