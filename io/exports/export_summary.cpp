#include "io/exports/export_summary.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "io/atomic_output.hpp"
#include "io/geo/projection.hpp"

namespace tideplan {
namespace {

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\', out += c;
    else if (static_cast<unsigned char>(c) < 0x20) out += ' ';
    else out += c;
  }
  return out + "\"";
}

std::string num(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string time_or_null(double t) { return std::isfinite(t) ? quoted(format_iso8601(t)) : "null"; }

std::string position(const Projection& p, double x, double y) {
  double lon, lat;
  p.to_geo(x, y, lon, lat);
  char buf[160];
  std::snprintf(buf, sizeof buf, "{\"x_m\": %.1f, \"y_m\": %.1f, \"lon\": %.6f, \"lat\": %.6f}", x, y, lon, lat);
  return buf;
}

// The ensemble (docs/ensembles.md): the central best deployment's time to target in each
// member, both ways of flying it, and the rendezvous odds.
std::string ensemble_json(const Projection& proj, const EnsembleSummary& e) {
  const auto list = [](const std::vector<double>& v) {
    std::string out = "[";
    for (std::size_t k = 0; k < v.size(); ++k) out += (k ? ", " : "") + num(v[k]);
    return out + "]";
  };
  std::ostringstream j;
  j << "{\"members\": " << e.members << ", \"statistic\": " << quoted(statistic_name(e.statistic))
    << ", \"deadline\": " << (e.deadline ? time_or_null(*e.deadline) : "null") << ", \"plan\": ";
  if (e.plan)
    j << "{\"position\": " << position(proj, e.plan->x_m, e.plan->y_m) << ", \"departure\": "
      << time_or_null(e.plan->departure) << ", \"central_time_s\": " << num(e.plan->central_time_s)
      << ", \"robust_departure\": " << time_or_null(e.plan->robust_departure) << ", \"robust_time_s\": "
      << num(e.plan->robust_time_s)
      << ", \"own_feedback_s\": " << list(e.plan->own_feedback_s) << ", \"plan_headings_s\": "
      << list(e.plan->plan_headings_s) << "}";
  else
    j << "null";
  j << ", \"rendezvous\": [";
  for (std::size_t k = 0; k < e.rendezvous.size(); ++k) {
    const RendezvousOdds& o = e.rendezvous[k];
    j << (k ? ", " : "") << "{\"plan\": " << quoted(o.plan) << ", \"follower\": " << quoted(o.follower)
      << ", \"band_s\": " << num(o.band_s) << ", \"members\": " << o.members << ", \"probability\": "
      << num(o.probability) << ", \"mismatch_s\": " << list(o.mismatch_s) << "}";
  }
  j << "]}";
  return j.str();
}

// The mission's schedules: per stop its window and the plan's times, with the totals.
std::string mission_json(const Projection& proj, const MissionProducts& m) {
  std::ostringstream j;
  j << "{\"schedules\": [";
  for (std::size_t k = 0; k < m.schedules.size(); ++k) {
    const MissionSchedule& s = m.schedules[k];
    j << (k ? ",\n    " : "\n    ") << "{\"name\": " << quoted(s.name) << ", \"status\": " << quoted(to_string(s.status))
      << ", \"launch\": " << time_or_null(s.launch) << ", \"launch_position\": " << position(proj, s.launch_x_m, s.launch_y_m)
      << ", \"end\": " << time_or_null(s.end) << ", \"total_s\": " << num(s.total_s())
      << ", \"expected_s\": " << num(s.expected_s) << ", \"stops\": [";
    for (std::size_t q = 0; q < s.stops.size(); ++q) {
      const MissionStop& p = s.stops[q];
      j << (q ? ", " : "") << "{\"name\": " << quoted(p.name) << ", \"position\": " << position(proj, p.x_m, p.y_m)
        << ", \"radius_m\": " << num(p.radius_m) << ", \"survey_s\": " << num(p.survey_s)
        << ", \"window\": [" << time_or_null(p.window_start) << ", " << time_or_null(p.window_end) << "]"
        << ", \"arrival\": " << time_or_null(p.arrival) << ", \"survey_start\": " << time_or_null(p.survey_start)
        << ", \"survey_end\": " << time_or_null(p.survey_end) << ", \"wait_s\": " << num(p.wait_s())
        << ", \"leg_length_m\": " << num(p.leg_length_m) << ", \"window_met\": " << (p.window_met() ? "true" : "false")
        << "}";
    }
    j << "]}";
  }
  j << "],\n    \"by_launch_time\": [";
  for (std::size_t k = 0; k < m.by_launch_time.size(); ++k) {
    const LaunchComparison& c = m.by_launch_time[k];
    j << (k ? ", " : "") << "{\"launch\": " << time_or_null(c.launch) << ", \"optimal_s\": " << num(c.optimal_s)
      << ", \"greedy_s\": " << num(c.greedy_s) << "}";
  }
  j << "]}";
  return j.str();
}

// The energy plan (docs/energy.md) and its speed schedule, from the trajectory "energy/...".
std::string energy_json(const Projection& proj, const EnergyPlan& e, const std::vector<NamedTrajectory>& trajectories) {
  std::ostringstream j;
  j << "{\"position\": " << position(proj, e.x_m, e.y_m) << ", \"departure\": " << time_or_null(e.departure)
    << ", \"predicted_wh\": " << num(e.predicted_j / 3600) << ", \"flown_wh\": " << num(e.used_j / 3600)
    << ", \"duration_s\": " << num(e.travel_s) << ", \"min_speed_mps\": " << num(e.min_speed_mps)
    << ", \"max_speed_mps\": " << num(e.max_speed_mps) << ", \"time_weight_j_per_s\": " << num(e.time_weight_j_per_s)
    << ", \"battery_wh\": " << (e.battery_wh ? num(*e.battery_wh) : "null") << ", \"candidate_cells\": " << e.candidates
    << ", \"time_plan\": {\"departure\": " << time_or_null(e.time_plan_departure)
    << ", \"duration_s\": " << num(e.time_plan_s) << ", \"energy_wh\": " << num(e.time_plan_j / 3600) << "}"
    << ", \"saving\": " << num(e.saving()) << ", \"pareto\": [";
  for (std::size_t k = 0; k < e.pareto.size(); ++k) {
    const ParetoPoint& q = e.pareto[k];
    j << (k ? ", " : "") << "{\"time_weight_j_per_s\": " << num(q.time_weight_j_per_s) << ", \"departure\": "
      << time_or_null(q.departure) << ", \"duration_s\": " << num(q.travel_s) << ", \"energy_wh\": " << num(q.energy_j / 3600)
      << "}";
  }
  j << "], \"schedule\": [";
  for (const NamedTrajectory& t : trajectories) {
    if (t.name.rfind("energy/", 0) != 0) continue;
    bool first = true;
    for (const TrajectoryPoint& q : t.path.points) {
      j << (first ? "" : ", ") << "[" << num(q.time - t.path.departure) << ", " << num(q.speed_through_water_mps) << ", "
        << num(q.energy_used_j / 3600) << "]";
      first = false;
    }
  }
  j << "]}";
  return j.str();
}

// What choosing the travel depth saves (docs/depth.md).
std::string depth_json(const Projection& proj, const PlaneGrid& g, const DepthSummary& d) {
  std::ostringstream j;
  j << "{\"depths_m\": [";
  for (std::size_t k = 0; k < d.depths_m.size(); ++k) j << (k ? ", " : "") << num(d.depths_m[k]);
  j << "], \"vertical_speed_mps\": " << num(d.vertical_speed_mps) << ", \"cells\": " << d.cells
    << ", \"median_saving_s\": " << num(d.median_saving_s) << ", \"p95_saving_s\": " << num(d.p95_saving_s)
    << ", \"max_saving_s\": " << num(d.max_saving_s) << ", \"max_saving_share\": " << num(d.max_saving_share)
    << ", \"max_saving_position\": " << position(proj, g.x(d.max_saving_i), g.y(d.max_saving_j))
    << ", \"cells_saving_minute\": " << d.cells_saving_minute
    << ", \"median_vs_depth_average_s\": " << num(d.median_vs_average_s)
    << ", \"cells_depth_average_off_minute\": " << d.cells_average_off_minute << ", \"cells_starting_at\": [";
  for (std::size_t k = 0; k < d.cells_starting_at.size(); ++k) j << (k ? ", " : "") << d.cells_starting_at[k];
  j << "], \"plan\": ";
  if (!d.planned) j << "null";
  else
    j << "{\"position\": " << position(proj, d.x_m, d.y_m) << ", \"departure\": " << time_or_null(d.departure)
      << ", \"start_depth_m\": " << num(d.start_depth_m) << ", \"predicted_s\": " << num(d.predicted_s)
      << ", \"duration_s\": " << num(d.flown_s) << ", \"depth_changes\": " << d.depth_changes
      << ", \"fixed_depth_m\": " << num(d.fixed_depth_m) << ", \"fixed_departure\": " << time_or_null(d.fixed_departure)
      << ", \"fixed_duration_s\": " << num(d.fixed_s) << "}";
  j << "}";
  return j.str();
}

}  // namespace

void write_export_summary(const std::filesystem::path& path, const Scenario& s, const ExportProvenance& prov,
                          const MapsArtefact& maps, const std::vector<std::string>& rasters) {
  const std::optional<BestDeployment>& best = maps.best;
  const std::vector<NamedTrajectory>& trajectories = maps.trajectories;
  const Projection proj(maps.crs_wkt);
  std::ostringstream j;
  j << "{\n  \"scenario\": " << quoted(s.name) << ",\n  \"figures\": " << (s.exports.figures ? "true" : "false")
    << ",\n  \"report\": " << (s.exports.report ? "true" : "false") << ",\n";
  j << "  \"value_contours\": {\"after_window_start_s\": " << num(s.exports.value_contours_after_s)
    << ", \"step_s\": " << num(s.exports.value_contours_step_s) << "},\n";
  j << "  \"provenance\": {";
  bool first = true;
  for (const auto& [k, v] : prov.metadata()) j << (first ? "" : ", ") << quoted(k) << ": " << quoted(v), first = false;
  j << "},\n";
  j << "  \"vehicle\": {\"name\": " << quoted(maps.vehicle_name) << ", \"speed_mps\": " << num(maps.speed_mps) << "},\n";
  j << "  \"target\": " << position(proj, maps.target.x_m, maps.target.y_m).insert(1, "\"radius_m\": " + num(maps.target.radius_m) + ", ")
    << ",\n";
  j << "  \"candidate_area\": " << (s.deployment.candidate_area.empty() ? "null" : quoted(s.deployment.candidate_area.string()))
    << ",\n";
  j << "  \"allowed_departures\": [";
  for (std::size_t k = 0; k < maps.allowed.size(); ++k)
    j << (k ? ", " : "") << "[" << time_or_null(maps.allowed[k].first) << ", " << time_or_null(maps.allowed[k].second) << "]";
  j << "],\n";
  j << "  \"best_deployment\": ";
  if (best)
    j << "{\"position\": " << position(proj, best->x_m, best->y_m) << ", \"departure\": " << time_or_null(best->departure)
      << ", \"arrival\": " << time_or_null(best->arrival) << ", \"time_to_target_s\": " << num(best->time_to_target_s)
      << ", \"velocity_gain\": " << num(best->velocity_gain) << ", \"candidate_cells\": " << best->candidates << "}";
  else
    j << "null";
  j << ",\n  \"rendezvous\": [";
  for (std::size_t k = 0; k < maps.rendezvous.size(); ++k) {
    const RendezvousPair& r = maps.rendezvous[k];
    std::size_t band = 0, feasible = 0;
    for (std::size_t p = 0; p < r.maps.band.size(); ++p) band += r.maps.band[p], feasible += r.maps.free_feasible[p];
    j << (k ? ",\n    " : "\n    ") << "{\"plan\": " << quoted(r.plan) << ", \"follower\": " << quoted(r.follower)
      << ", \"mode\": " << quoted(r.free_departure ? "free" : "same") << ", \"leader_start\": "
      << position(proj, r.leader_x_m, r.leader_y_m) << ", \"leader_departure\": " << time_or_null(r.maps.leader_departure)
      << ", \"leader_arrival\": " << time_or_null(r.maps.leader_arrival) << ", \"band_s\": " << num(r.maps.band_s)
      << ", \"leader_speed_mps\": " << num(r.leader_speed_mps) << ", \"follower_speed_mps\": " << num(r.follower_speed_mps)
      << ", \"band_cells\": " << band << ", \"free_feasible_cells\": " << feasible << "}";
  }
  j << "],\n  \"trajectories\": [";
  for (std::size_t k = 0; k < trajectories.size(); ++k) {
    const NamedTrajectory& t = trajectories[k];
    const bool reached = t.path.status == TrajectoryStatus::reached;
    j << (k ? ",\n    " : "\n    ") << "{\"name\": " << quoted(t.name) << ", \"status\": " << quoted(to_string(t.path.status))
      << ", \"speed_mps\": " << num(t.speed_mps) << ", \"departure\": " << time_or_null(t.path.departure)
      << ", \"arrival\": " << (reached ? time_or_null(t.path.arrival) : "null")
      << ", \"duration_s\": " << (reached ? num(t.path.travel_time_s()) : "null")
      << ", \"length_m\": " << (reached ? num(t.path.path_length_m) : "null") << ", \"mismatch_s\": " << num(t.mismatch_s)
      << ", \"start\": "
      << (t.path.points.empty() ? "null" : position(proj, t.path.points[0].x_m, t.path.points[0].y_m)) << "}";
  }
  j << "],\n  \"mission\": " << (maps.mission ? mission_json(proj, *maps.mission) : "null");
  j << ",\n  \"ensemble\": " << (maps.ensemble ? ensemble_json(proj, *maps.ensemble) : "null");
  // schedule: [seconds since departure, speed through the water (m/s), energy used (Wh)] per point.
  j << ",\n  \"energy\": " << (maps.energy ? energy_json(proj, *maps.energy, trajectories) : "null");
  j << ",\n  \"depth\": " << (maps.depth ? depth_json(proj, maps.grid, *maps.depth) : "null");
  j << ",\n  \"rasters\": [";
  for (std::size_t k = 0; k < rasters.size(); ++k) j << (k ? ", " : "") << quoted(rasters[k]);
  j << "]\n}\n";
  AtomicOutput file(path);
  {
    std::ofstream out(file.temporary());
    out << j.str();
    if (!out) throw std::runtime_error(path.string() + ": cannot write");
  }
  file.commit();
}

}  // namespace tideplan
