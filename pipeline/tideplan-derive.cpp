// Stage: value.nc + flow.nc -> maps.nc. Deployment maps, isochrones, rendezvous maps and the
// optimal trajectories of every rendezvous vehicle with a chosen start.
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>

#include "core/errors.hpp"
#include "io/flow_artefact.hpp"
#include "io/log.hpp"
#include "io/maps_artefact.hpp"
#include "io/place.hpp"
#include "io/value_artefact.hpp"
#include "pipeline/stage/stage_main.hpp"

using namespace tideplan;

namespace {

std::string fmt(const char* f, double a, double b = 0, double c = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

struct Inputs {
  const Scenario& s;
  const ValueArtefact& values;
  std::map<double, std::unique_ptr<ValueSampler>> samplers;

  const ValueSampler& sampler(double speed, const std::string& key) {
    for (auto& [sp, smp] : samplers)
      if (std::fabs(sp - speed) < 1e-6) return *smp;
    if (const ValueFunction* v = values.for_speed(speed)) return *(samplers[speed] = std::make_unique<ValueSampler>(*v));
    throw InputError(s.artefact("value.nc").string() + ": no value function for " + key + " = " +
                     fmt("%.3f", speed) + " m/s (expected one per speed of the scenario; rerun tideplan-solve)");
  }

  void check_departure(UtcSeconds t, const std::string& key) const {
    const auto& d = values.by_speed.front().departures;
    if (t < d.front() - 1e-6 || t > d.back() + 1e-6)
      throw InputError(s.file.string() + ": key '" + key + "': " + format_iso8601(t) +
                       " lies outside the departure window " + format_iso8601(d.front()) + " to " +
                       format_iso8601(d.back()));
  }
  PlanePoint place_in_grid(const Place& p, const std::string& key) const {
    const PlanePoint q = place_to_plane(p, values.crs_wkt);
    if (!values.by_speed.front().grid.contains(q.x_m, q.y_m))
      throw InputError(s.file.string() + ": key '" + key + "': the place (" + fmt("%.0f, %.0f", q.x_m, q.y_m) +
                       ") m lies outside the grid");
    return q;
  }
};

void run_rendezvous(Inputs& in, const CurrentSampler& current, const DepartureChoice& choice, MapsArtefact& out) {
  const Scenario& s = in.s;
  for (std::size_t k = 0; k < s.rendezvous.size(); ++k) {
    const RendezvousPlan& plan = s.rendezvous[k];
    const std::string key = "rendezvous[" + std::to_string(k) + "]";
    in.check_departure(plan.leader_departure, key + ".leader.departure");
    const PlanePoint x1 = in.place_in_grid(plan.leader_start, key + ".leader");
    const ValueSampler& leader = in.sampler(plan.leader_speed_mps, key + ".leader.speed_mps");
    const auto V1 = leader_time_to_target(leader, {plan.leader_departure, x1.x_m, x1.y_m});
    const UtcSeconds a1 = V1 ? plan.leader_departure + *V1 : NAN;
    if (V1)
      Log::info(plan.name + ": leader leaves " + format_iso8601(plan.leader_departure) + ", arrives " +
                format_iso8601(a1) + " (" + format_duration(*V1) + ")");
    else
      Log::warn(plan.name + ": the leader cannot reach the target from its start at " +
                format_iso8601(plan.leader_departure) + "; its rendezvous maps are empty");

    NamedTrajectory lead;
    lead.name = plan.name + "/leader";
    lead.plan_index = static_cast<int>(k);
    lead.role = TrajectoryRole::leader;
    lead.speed_mps = plan.leader_speed_mps;
    lead.mismatch_s = NAN;
    lead.path = optimal_trajectory(leader, current, out.target, plan.leader_departure, x1.x_m, x1.y_m);
    const bool lead_reached = lead.path.status == TrajectoryStatus::reached;
    out.trajectories.push_back(lead);

    for (std::size_t m = 0; m < plan.followers.size(); ++m) {
      const RendezvousFollower& fo = plan.followers[m];
      const std::string fkey = key + ".followers[" + std::to_string(m) + "]";
      const ValueSampler& follower = in.sampler(fo.speed_mps, fkey + ".speed_mps");
      RendezvousPair pair;
      pair.plan = plan.name;
      pair.follower = fo.name;
      pair.plan_index = static_cast<int>(k);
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
        pair.maps = rendezvous_maps(follower, choice, plan.leader_departure, a1, plan.band_s);
        std::size_t band = 0, feasible = 0;
        for (std::size_t p = 0; p < pair.maps.band.size(); ++p) band += pair.maps.band[p], feasible += pair.maps.free_feasible[p];
        Log::info(plan.name + "/" + fo.name + ": " + std::to_string(band) + " cells in the same-departure band, " +
                  std::to_string(feasible) + " cells with a free departure within the band");
      }
      out.rendezvous.push_back(std::move(pair));

      if (!fo.start) continue;
      const PlanePoint x2 = in.place_in_grid(*fo.start, fkey + ".start");
      NamedTrajectory t;
      t.name = plan.name + "/" + fo.name;
      t.plan_index = static_cast<int>(k);
      t.role = TrajectoryRole::follower;
      t.speed_mps = fo.speed_mps;
      t.mismatch_s = NAN;
      UtcSeconds departure = plan.leader_departure;
      bool can_leave = V1.has_value();
      if (fo.free_departure && V1) {
        const MatchedDeparture md = rendezvous_departure_at(follower, choice, x2.x_m, x2.y_m, a1);
        can_leave = md.found;
        departure = md.time;
      }
      if (can_leave) t.path = optimal_trajectory(follower, current, out.target, departure, x2.x_m, x2.y_m);
      else t.path.departure = departure;
      if (t.path.status == TrajectoryStatus::reached && lead_reached) t.mismatch_s = t.path.arrival - lead.path.arrival;
      Log::info(t.name + ": leaves " + format_iso8601(departure) + ", " + to_string(t.path.status) +
                (std::isnan(t.mismatch_s) ? "" : fmt(", arrives %.0f s after the leader", t.mismatch_s)));
      out.trajectories.push_back(std::move(t));
    }
  }
}

void run(const StageContext& ctx) {
  const Scenario& s = ctx.scenario;
  const ValueArtefact values = read_values(s.artefact("value.nc"));
  const FlowField flow = read_flow(s.artefact("flow.nc"));
  if (values.by_speed.empty()) throw InputError(s.artefact("value.nc").string() + ": no value function");
  if (!flow.grid.same_as(values.by_speed.front().grid))
    throw InputError(s.artefact("value.nc").string() + ": grid differs from " + s.artefact("flow.nc").string() +
                     " (expected value.nc solved from this flow.nc; rerun tideplan-solve)");
  Inputs in{s, values, {}};
  const CurrentSampler current(flow);
  const ValueSampler& main = in.sampler(s.vehicle.speed_mps, "vehicle.speed_mps");

  MapsArtefact out;
  out.grid = flow.grid;
  out.crs_wkt = values.crs_wkt;
  out.target = values.target;
  out.speed_mps = s.vehicle.speed_mps;
  out.allowed = s.deployment.allowed_departures;
  const DepartureChoice choice(main.value_function().departures, out.allowed, main.value_function().horizon_end);
  if (choice.empty())
    throw InputError(s.file.string() + ": key 'deployment.allowed_departures': no interval overlaps the departure window " +
                     format_iso8601(main.value_function().departures.front()) + " to " +
                     format_iso8601(main.value_function().departures.back()));

  DeploymentOptions opt;
  opt.allowed = out.allowed;
  opt.threads = s.solver.threads;
  out.deployment = deployment_maps(main, current, out.target, opt);
  Log::info(std::to_string(out.deployment.reachable_cells) + " cells can reach the target; gain map of their optimal paths in " +
            fmt("%.2f s", out.deployment.gain_seconds) + " (" + std::to_string(out.deployment.paths_lost) + " paths lost)");

  std::vector<UtcSeconds> iso = s.deployment.isochrone_departures;
  for (std::size_t k = 0; k < iso.size(); ++k)
    in.check_departure(iso[k], "deployment.isochrone_departures[" + std::to_string(k) + "]");
  if (iso.empty()) iso.push_back(main.value_function().departures.front());
  out.isochrones = isochrones(main, iso, s.deployment.isochrone_step_s);

  run_rendezvous(in, current, choice, out);
  write_maps(s.artefact("maps.nc"), out, {"tideplan-derive", s.name, ""});
  Log::info("wrote " + s.artefact("maps.nc").string());
}

StageFiles files(const Scenario& s) {
  return {{s.artefact("value.nc"), s.artefact("flow.nc")}, {s.artefact("maps.nc")}};
}

}  // namespace

int main(int argc, char** argv) {
  return run_stage(argc, argv, {"tideplan-derive",
                                "Deployment maps, isochrones, rendezvous maps and trajectories from value.nc (maps.nc)",
                                nullptr, run, files});
}
