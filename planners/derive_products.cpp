#include "planners/derive_products.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>

#include "planners/best_deployment.hpp"
#include "planners/deployment_maps.hpp"
#include "planners/isochrones.hpp"
#include "planners/rendezvous.hpp"
#include "planners/trajectory.hpp"

namespace tideplan {
namespace {

std::string fmt(const char* f, double a, double b = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

struct Context {
  ValueSamplers& samplers;
  const CurrentSampler& current;
  const DepartureChoice& choice;
  const TargetDisc& target;
  const SolverSettings& solved_with;  // value.nc's: its flown approaches
  std::vector<DeriveNote>& notes;
  std::map<double, std::unique_ptr<TargetApproach>> approaches{};
  void info(const std::string& t) { notes.push_back({false, t}); }
  // A plan's path: the feedback law, with the final approach the solver's V assumes next to the disc.
  Trajectory path(const ValueSampler& value, UtcSeconds t0, double x, double y) {
    const double speed = value.value_function().speed_mps;
    std::unique_ptr<TargetApproach>& a = approaches[speed];
    if (!a)
      a = std::make_unique<TargetApproach>(current.flow(), target, speed, nullptr, flown_approach_options(solved_with));
    TrajectoryOptions opt;
    opt.final_approach = a.get();
    return optimal_trajectory(value, current, target, t0, x, y, opt);
  }
  void warn(const std::string& t) { notes.push_back({true, t}); }
};

NamedTrajectory plan_path(const std::string& name, int plan, TrajectoryRole role, double speed, Trajectory path) {
  NamedTrajectory t;
  t.name = name;
  t.plan_index = plan;
  t.role = role;
  t.speed_mps = speed;
  t.mismatch_s = NAN;
  t.path = std::move(path);
  return t;
}

void plan_rendezvous(Context& c, int index, const RendezvousRequest& plan, DerivedProducts& out) {
  const PlanePoint x1 = plan.leader_start;
  const ValueSampler& leader = c.samplers.at(plan.leader_speed_mps);
  const auto V1 = leader_time_to_target(leader, {plan.leader_departure, x1.x_m, x1.y_m});
  const UtcSeconds a1 = V1 ? plan.leader_departure + *V1 : NAN;
  if (V1)
    c.info(plan.name + ": leader leaves " + format_iso8601(plan.leader_departure) + ", arrives " + format_iso8601(a1) +
           " (" + format_duration(*V1) + ")");
  else
    c.warn(plan.name + ": the leader cannot reach the target from its start at " +
           format_iso8601(plan.leader_departure) + "; its rendezvous maps are empty");

  const NamedTrajectory& lead = out.trajectories.emplace_back(plan_path(
      plan.name + "/leader", index, TrajectoryRole::leader, plan.leader_speed_mps,
      c.path(leader, plan.leader_departure, x1.x_m, x1.y_m)));
  const bool lead_reached = lead.path.status == TrajectoryStatus::reached;
  const UtcSeconds lead_arrival = lead.path.arrival;

  for (const FollowerRequest& fo : plan.followers) {
    const ValueSampler& follower = c.samplers.at(fo.speed_mps);
    RendezvousPair pair;
    pair.plan = plan.name;
    pair.follower = fo.name;
    pair.plan_index = index;
    pair.free_departure = fo.free_departure;
    pair.leader_speed_mps = plan.leader_speed_mps;
    pair.follower_speed_mps = fo.speed_mps;
    pair.leader_x_m = x1.x_m;
    pair.leader_y_m = x1.y_m;
    pair.leader_reachable = V1.has_value();
    pair.maps.leader_departure = plan.leader_departure;
    pair.maps.leader_arrival = a1;
    pair.maps.band_s = plan.band_s;
    if (V1) {
      pair.maps = rendezvous_maps(follower, c.choice, plan.leader_departure, a1, plan.band_s);
      std::size_t band = 0, feasible = 0;
      for (std::size_t p = 0; p < pair.maps.band.size(); ++p) band += pair.maps.band[p], feasible += pair.maps.free_feasible[p];
      c.info(plan.name + "/" + fo.name + ": " + std::to_string(band) + " cells in the same-departure band, " +
             std::to_string(feasible) + " cells with a free departure within the band");
    }
    out.rendezvous.push_back(std::move(pair));

    if (!fo.start) continue;
    const PlanePoint x2 = *fo.start;
    UtcSeconds departure = plan.leader_departure;
    bool can_leave = V1.has_value();
    if (fo.free_departure && V1) {
      const MatchedDeparture md = rendezvous_departure_at(follower, c.choice, x2.x_m, x2.y_m, a1);
      can_leave = md.found;
      departure = md.time;
    }
    Trajectory path;
    if (can_leave) path = c.path(follower, departure, x2.x_m, x2.y_m);
    else path.departure = departure;
    NamedTrajectory t = plan_path(plan.name + "/" + fo.name, index, TrajectoryRole::follower, fo.speed_mps, std::move(path));
    if (t.path.status == TrajectoryStatus::reached && lead_reached) t.mismatch_s = t.path.arrival - lead_arrival;
    c.info(t.name + ": leaves " + format_iso8601(departure) + ", " + to_string(t.path.status) +
           (std::isnan(t.mismatch_s) ? "" : fmt(", arrives %.0f s after the leader", t.mismatch_s)));
    out.trajectories.push_back(std::move(t));
  }
}

}  // namespace

DerivedProducts derive_products(const DeriveRequest& request, const std::vector<ValueFunction>& by_speed,
                                const FlowField& flow, const TargetDisc& target, std::vector<DeriveNote>& notes) {
  const CurrentSampler current(flow);
  ValueSamplers samplers(by_speed, &current);
  const ValueSampler& main_value = samplers.at(request.speed_mps);
  const ValueFunction& v = main_value.value_function();
  const DepartureChoice choice(v.departures, request.allowed, v.horizon_end);
  Context c{samplers, current, choice, target, request.solved_with, notes};

  DerivedProducts out;
  out.grid = flow.grid;
  out.target = target;
  out.vehicle_name = request.vehicle_name;
  out.speed_mps = request.speed_mps;
  out.allowed = request.allowed;

  DeploymentOptions opt;
  opt.allowed = request.allowed;
  opt.threads = request.threads;
  const DeploymentMaps deployment = deployment_maps(main_value, current, target, opt);
  c.info(std::to_string(deployment.reachable_cells) + " cells can reach the target; gain map of their optimal paths in " +
         fmt("%.2f s", deployment.gain_seconds) + " (" + std::to_string(deployment.paths_lost) + " paths lost)");
  out.layers = deployment_layers(deployment);
  out.reachable_cells = deployment.reachable_cells;
  out.gain_paths_lost = deployment.paths_lost;

  out.best = best_deployment(deployment, target, request.candidate);
  if (out.best)
    out.trajectories.push_back(plan_path("deployment/" + request.vehicle_name, -1, TrajectoryRole::leader,
                                         request.speed_mps,
                                         c.path(main_value, out.best->departure, out.best->x_m, out.best->y_m)));
  else
    c.warn("no candidate cell can reach the target in the allowed departures: no best deployment");

  std::vector<UtcSeconds> iso = request.isochrone_departures;
  if (iso.empty()) iso.push_back(v.departures.front());
  out.isochrones = isochrones(main_value, iso, request.isochrone_step_s);

  for (std::size_t k = 0; k < request.rendezvous.size(); ++k)
    plan_rendezvous(c, static_cast<int>(k), request.rendezvous[k], out);
  return out;
}

}  // namespace tideplan
