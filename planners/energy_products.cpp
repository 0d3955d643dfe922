#include "planners/energy_products.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "planners/departure_choice.hpp"
#include "planners/energy_trajectory.hpp"

namespace tideplan {
namespace {

constexpr double kJoulesPerWh = 3600.0;

std::string fmt(const char* f, double a, double b = 0, double c = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

}  // namespace

void derive_energy_products(const DeriveRequest& request, const ValueFunction& energy,
                            const std::vector<ValueFunction>& pareto, const CurrentSampler& current,
                            const ValueFunction* least_time, DerivedProducts& out, std::vector<DeriveNote>& notes) {
  const PlaneGrid& g = energy.grid;
  const std::size_t n = g.size();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const MapLayer* t_star = out.layer("deploy_time");
  const MapLayer* v_star = out.layer("time_to_target");
  if (!t_star || !v_star) throw std::logic_error("derive_energy_products: the deployment maps come first");
  const DepartureChoice choice(energy.departures, request.allowed, energy.horizon_end);
  const double c_full = energy.cost.top_rate();
  // The budget is compared with the cost E, which is the energy when the time weight is 0 and
  // more than it otherwise: on the safe side.
  std::vector<double> t_e(n, nan), e_star(n, nan), e_time(n, nan), saving(n, nan), shift(n, nan), margin(n, nan);
  std::size_t reachable = 0, within = 0;
  for (std::size_t p = 0; p < n; ++p) {
    if (std::isfinite(v_star->values[p])) e_time[p] = c_full * v_star->values[p] / kJoulesPerWh;
    const BestDeparture b = choice.best(&energy.seconds[p], n, 0.5 * energy.unreachable_s);
    if (!b.found) continue;
    ++reachable;
    t_e[p] = b.time;
    e_star[p] = b.value_s / kJoulesPerWh;
    if (std::isfinite(e_time[p]) && e_time[p] > 0) saving[p] = 1 - e_star[p] / e_time[p];
    if (std::isfinite(t_star->values[p])) shift[p] = b.time - t_star->values[p];
    if (request.battery_wh && e_star[p] <= *request.battery_wh) margin[p] = *request.battery_wh - e_star[p], ++within;
  }
  using enum LayerValues;
  using enum LayerRamp;
  out.layers.push_back(make_layer("energy_deploy_time", "best departure time for energy t*_E (least E), refined between layers",
                             "", utc_time, "t*_E: best departure time for energy", sequential, t_e));
  out.layers.push_back(make_layer("energy_to_target",
                             "least energy to the target E(t*_E, x), the vehicle choosing its speed (plus the time "
                             "weight times the time when that is not 0)",
                             "W h", quantity, "energy to target E(t*_E, x), Wh", sequential, e_star));
  out.layers.push_back(make_layer("energy_at_full_speed", "energy of the minimum-time plan at full speed, c(s_max) V(t*, x)",
                             "W h", quantity, "", sequential, e_time));
  out.layers.push_back(make_layer("energy_saving", "share of the full-speed minimum-time plan's energy the energy plan saves",
                             "1", quantity, "energy saved against full speed (share)", sequential, saving));
  out.layers.push_back(make_layer("energy_departure_shift", "t*_E - t*: leaving for energy instead of for time", "s",
                             quantity, "", diverging, shift));
  if (request.battery_wh)
    out.layers.push_back(make_layer("energy_budget_margin", "battery budget left on arrival where the energy plan fits in it",
                               "W h", quantity, "battery left on arrival (Wh)", sequential, margin));
  notes.push_back({false, std::to_string(reachable) + " cells can reach the target at some energy" +
                              (request.battery_wh ? fmt("; %.0f within the %.0f Wh budget", double(within), *request.battery_wh)
                                                  : std::string())});

  // The candidate cell of least energy (ties: the earliest departure, then the first cell).
  EnergyPlan plan;
  bool found = false;
  double least_wh = 0;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const std::size_t p = g.index(i, j);
      if (!std::isfinite(e_star[p]) || (!request.candidate.empty() && !request.candidate[p])) continue;
      if (out.target.contains(g.x(i), g.y(j))) continue;
      ++plan.candidates;
      if (!found || e_star[p] < least_wh || (e_star[p] == least_wh && t_e[p] < plan.departure)) {
        found = true;
        plan.i = i, plan.j = j, plan.x_m = g.x(i), plan.y_m = g.y(j);
        plan.departure = t_e[p];
        least_wh = e_star[p];
      }
    }
  if (!found) {
    notes.push_back({true, "no candidate cell can reach the target in the allowed departures: no energy plan"});
    return;
  }
  const std::size_t p = g.index(plan.i, plan.j);
  plan.predicted_j = least_wh * kJoulesPerWh;
  plan.battery_wh = request.battery_wh;
  plan.time_plan_departure = t_star->values[p];
  plan.time_plan_s = v_star->values[p];
  plan.time_plan_j = e_time[p] * kJoulesPerWh;
  const ValueSampler sampler(energy, &current);
  const TargetApproach approach = energy_final_approach(current.flow(), out.target, energy.cost, request.solved_with);
  std::optional<ValueSampler> time_sampler;
  std::optional<TargetApproach> time_approach;
  std::optional<FullSpeedPlan> full_speed;
  if (least_time && std::fabs(least_time->speed_mps - energy.cost.top_speed()) < 1e-9) {
    time_sampler.emplace(*least_time, &current);
    time_approach.emplace(current.flow(), out.target, least_time->speed_mps, nullptr,
                          flown_approach_options(request.solved_with));
    full_speed.emplace(FullSpeedPlan{*time_sampler, &*time_approach});
  }
  const FullSpeedPlan* fast = full_speed ? &*full_speed : nullptr;
  EnergyPath path = least_energy_path(sampler, current, out.target, plan.departure, plan.x_m, plan.y_m, &approach, fast);
  plan.used_j = path.path.status == TrajectoryStatus::reached ? path.energy_used_j : nan;
  plan.travel_s = path.path.status == TrajectoryStatus::reached ? path.path.travel_time_s() : nan;
  plan.min_speed_mps = plan.max_speed_mps = nan;  // fmin and fmax skip a NaN
  for (const TrajectoryPoint& q : path.path.points) {
    plan.min_speed_mps = std::fmin(plan.min_speed_mps, q.speed_through_water_mps);
    plan.max_speed_mps = std::fmax(plan.max_speed_mps, q.speed_through_water_mps);
  }
  plan.time_weight_j_per_s = energy.cost.time_weight;
  notes.push_back({false, "energy plan from (" + fmt("%.0f, %.0f", plan.x_m, plan.y_m) + ") leaving " +
                              format_iso8601(plan.departure) + ": " +
                              fmt("%.1f Wh predicted, %.1f Wh flown in ", plan.predicted_j / kJoulesPerWh,
                                  plan.used_j / kJoulesPerWh) +
                              format_duration(plan.travel_s) + fmt(" at %.2f-%.2f m/s", plan.min_speed_mps, plan.max_speed_mps) +
                              "; the minimum-time plan from there " +
                              fmt("%.1f Wh in ", plan.time_plan_j / kJoulesPerWh) + format_duration(plan.time_plan_s) +
                              fmt(" (%.0f %% saved)", 100 * plan.saving())});
  // The trade-off: from the same place, the least-cost plan at each time weight, flown.
  auto point = [&](const ValueFunction& cost, const EnergyPath& flown, UtcSeconds departure) {
    const bool reached = flown.path.status == TrajectoryStatus::reached;
    const double T = reached ? flown.path.travel_time_s() : nan;
    return ParetoPoint{cost.cost.time_weight, departure, T, reached ? flown.energy_used_j - cost.cost.time_weight * T : nan};
  };
  plan.pareto.push_back(point(energy, path, plan.departure));
  for (const ValueFunction& w : pareto) {
    const DepartureChoice c(w.departures, request.allowed, w.horizon_end);
    const BestDeparture b = c.best(&w.seconds[p], n, 0.5 * w.unreachable_s);
    if (!b.found) continue;
    const ValueSampler s(w, &current);
    const TargetApproach a = energy_final_approach(current.flow(), out.target, w.cost, request.solved_with);
    const FullSpeedPlan* same_top = fast && std::fabs(w.cost.top_speed() - energy.cost.top_speed()) < 1e-9 ? fast : nullptr;
    plan.pareto.push_back(
        point(w, least_energy_path(s, current, out.target, b.time, plan.x_m, plan.y_m, &a, same_top), b.time));
    const ParetoPoint& q = plan.pareto.back();
    notes.push_back({false, fmt("time weight %g J/s: leaves ", q.time_weight_j_per_s) + format_iso8601(q.departure) +
                                fmt(", %.1f Wh in ", q.energy_j / kJoulesPerWh) + format_duration(q.travel_s)});
  }
  path.path.expected_time_s = nan;  // E predicts the energy, not the time
  NamedTrajectory t;
  t.name = "energy/" + request.vehicle_name;
  t.speed_mps = energy.cost.top_speed();
  t.mismatch_s = nan;
  t.path = std::move(path.path);
  out.trajectories.push_back(std::move(t));
  out.energy = plan;
}

}  // namespace tideplan
