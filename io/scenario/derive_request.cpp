#include "io/scenario/derive_request.hpp"

#include <cstdio>

#include "core/errors.hpp"
#include "io/artefacts/artefact_names.hpp"
#include "io/geo/polygon_raster.hpp"
#include "io/scenario/place.hpp"
#include "io/stages/mission_in_water.hpp"

namespace tideplan {
namespace {

std::string fmt(const char* f, double a, double b = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

struct Checks {
  const Scenario& s;
  const ValueArtefact& values;

  const ValueFunction& main() const { return values.by_speed.front(); }
  void speed(double speed, const std::string& key) const {
    if (!values.for_speed(speed))
      throw InputError(s.artefact(artefacts::kValue).string() + ": no value function for " + key + " = " +
                       fmt("%.3f", speed) + " m/s (expected one per speed of the scenario; rerun tideplan-solve)");
  }
  UtcSeconds departure(UtcSeconds t, const std::string& key) const {
    const auto& d = main().departures;
    if (t < d.front() - 1e-6 || t > d.back() + 1e-6)
      throw InputError(s.file.string() + ": key '" + key + "': " + format_iso8601(t) +
                       " lies outside the departure window " + format_iso8601(d.front()) + " to " +
                       format_iso8601(d.back()));
    return t;
  }
  PlanePoint place(const Place& p, const std::string& key) const {
    const PlanePoint q = place_to_plane(p, values.crs_wkt);
    if (!main().grid.contains(q.x_m, q.y_m))
      throw InputError(s.file.string() + ": key '" + key + "': the place (" + fmt("%.0f, %.0f", q.x_m, q.y_m) +
                       ") m lies outside the grid");
    return q;
  }
  void allowed_meets_window() const {
    const auto& d = main().departures;
    const auto& allowed = s.deployment.allowed_departures;
    for (const auto& [a, b] : allowed)
      if (b >= d.front() - 1e-6 && a <= d.back() + 1e-6) return;
    if (!allowed.empty())
      throw InputError(s.file.string() + ": key 'deployment.allowed_departures': no interval overlaps the departure window " +
                       format_iso8601(d.front()) + " to " + format_iso8601(d.back()));
  }
};

}  // namespace

DeriveRequest derive_request(const Scenario& s, const ValueArtefact& values) {
  if (values.by_speed.empty()) throw InputError(s.artefact(artefacts::kValue).string() + ": no value function");
  const Checks check{s, values};
  DeriveRequest r;
  r.vehicle_name = s.vehicle.name;
  r.speed_mps = s.vehicle.speed_mps;
  check.speed(r.speed_mps, "vehicle.speed_mps");
  r.allowed = s.deployment.allowed_departures;
  check.allowed_meets_window();
  if (!s.deployment.candidate_area.empty())
    r.candidate = rasterize_polygons(s.deployment.candidate_area, check.main().grid, values.crs_wkt,
                                     "deployment.candidate_area");
  for (std::size_t k = 0; k < s.deployment.isochrone_departures.size(); ++k)
    r.isochrone_departures.push_back(check.departure(s.deployment.isochrone_departures[k],
                                                     "deployment.isochrone_departures[" + std::to_string(k) + "]"));
  r.isochrone_step_s = s.deployment.isochrone_step_s;
  r.solved_with = values.settings;
  r.threads = s.solver.threads;
  if (s.vehicle.energy) {
    if (!values.energy)
      throw InputError(s.artefact(artefacts::kValue).string() + ": vehicle.cost.energy is set but value.nc has no "
                       "least-energy value function (variable energy_value; rerun tideplan-solve)");
    r.energy = true;
    r.battery_wh = s.vehicle.energy->battery_wh;
  }

  for (std::size_t k = 0; k < s.rendezvous.size(); ++k) {
    const RendezvousPlan& plan = s.rendezvous[k];
    const std::string key = "rendezvous[" + std::to_string(k) + "]";
    RendezvousRequest q;
    q.name = plan.name;
    q.leader_departure = check.departure(plan.leader_departure, key + ".leader.departure");
    q.leader_start = check.place(plan.leader_start, key + ".leader");
    q.leader_speed_mps = plan.leader_speed_mps;
    check.speed(plan.leader_speed_mps, key + ".leader.speed_mps");
    q.band_s = plan.band_s;
    for (std::size_t m = 0; m < plan.followers.size(); ++m) {
      const RendezvousFollower& fo = plan.followers[m];
      const std::string fkey = key + ".followers[" + std::to_string(m) + "]";
      check.speed(fo.speed_mps, fkey + ".speed_mps");
      FollowerRequest f{fo.name, fo.speed_mps, fo.free_departure, std::nullopt};
      if (fo.start) f.start = check.place(*fo.start, fkey + ".start");
      q.followers.push_back(std::move(f));
    }
    r.rendezvous.push_back(std::move(q));
  }
  return r;
}

std::optional<MissionRequest> mission_request(const Scenario& s, const ValueArtefact& values, const FlowField& flow) {
  if (!s.mission.enabled()) return std::nullopt;
  const std::string value_nc = s.artefact(artefacts::kValue).string();
  const std::size_t stops = s.mission.sites.size() + 1;
  if (values.mission_stages.size() != stops)
    throw InputError(value_nc + ": " + std::to_string(values.mission_stages.size()) + " mission stages (expected " +
                     std::to_string(stops) + ", one per site and the recovery area, as the scenario's mission has; "
                     "rerun tideplan-solve)");
  const ValueFunction& first = values.mission_stages.front();
  DepartureWindow launch;
  launch.start = first.departures.front();
  launch.step_s = first.departures.size() > 1 ? first.departures[1] - first.departures[0] : s.window.departure_step_s;
  launch.count = static_cast<int>(first.departures.size());
  launch.horizon_end = first.horizon_end;
  MissionRequest r;
  r.mission = mission_in_water(s, flow, launch, values.target);
  for (const MissionSiteSpec& site : s.mission.sites) r.site_names.push_back(site.name);
  if (s.mission.launch) r.launch = Checks{s, values}.place(*s.mission.launch, "mission.launch");
  r.launch_step_s = s.window.departure_step_s;
  r.greedy = s.mission.compare_greedy && values.greedy_legs.size() == s.mission.sites.size() && !s.mission.sites.empty();
  return r;
}

}  // namespace tideplan
