#include "io/artefacts/maps_artefact.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/errors.hpp"
#include "io/artefacts/depth_summary.hpp"
#include "io/artefacts/energy_plan_summary.hpp"
#include "io/artefacts/ensemble_summary.hpp"
#include "io/artefacts/mission_schedules.hpp"
#include "io/atomic_output.hpp"
#include "io/cf_time.hpp"

namespace fs = std::filesystem;

namespace tideplan {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void fill_float(NcFile& nc, const std::string& var) {
  const float f = std::numeric_limits<float>::quiet_NaN();
  nc.check(nc_put_att_float(nc.id(), nc.var(var), "_FillValue", NC_FLOAT, 1, &f), "attribute '_FillValue' of " + var);
}
void fill_double(NcFile& nc, const std::string& var) {
  nc.check(nc_put_att_double(nc.id(), nc.var(var), "_FillValue", NC_DOUBLE, 1, &kNaN), "attribute '_FillValue' of " + var);
}

// A grid or per-item variable with its CF attributes.
void define(NcFile& nc, const std::string& name, nc_type type, const std::vector<std::string>& dims,
            const std::string& long_name, const std::string& units, bool on_grid) {
  nc.define_var(name, type, dims, on_grid);
  nc.put_att(name, "long_name", long_name);
  if (!units.empty()) nc.put_att(name, "units", units);
  if (units == kArtefactTimeUnits) {
    nc.put_att(name, "standard_name", "time");
    nc.put_att(name, "calendar", "standard");
  }
  // A coordinate variable (its own dimension) has no missing values, and CF forbids it one.
  const bool coordinate = dims.size() == 1 && dims[0] == name;
  if (type == NC_FLOAT && !coordinate) fill_float(nc, name);
  if (type == NC_DOUBLE && !coordinate) fill_double(nc, name);
  if (on_grid) attach_grid_mapping(nc, name);
}

// flag_values of the variable's own type, as CF requires (ubyte masks, int codes).
void flags(NcFile& nc, const std::string& var, const std::vector<int>& values, const std::string& meanings) {
  nc_type type = NC_INT;
  nc.check(nc_inq_vartype(nc.id(), nc.var(var), &type), "type of '" + var + "'");
  nc.put_att_typed(var, "flag_values", type, std::vector<double>(values.begin(), values.end()));
  nc.put_att(var, "flag_meanings", meanings);
}

std::string intervals_text(const std::vector<DepartureInterval>& allowed) {
  if (allowed.empty()) return "whole window";
  std::string s;
  for (const auto& [a, b] : allowed) s += (s.empty() ? "" : "; ") + format_iso8601(a) + "/" + format_iso8601(b);
  return s;
}


// The best deployment as global attributes (times in UTC seconds): absent when none.
void put_best_deployment(NcFile& nc, const std::optional<BestDeployment>& b) {
  if (!b) return;
  nc.put_att("", "best_deployment_i", double(b->i));
  nc.put_att("", "best_deployment_j", double(b->j));
  nc.put_att("", "best_deployment_x", b->x_m);
  nc.put_att("", "best_deployment_y", b->y_m);
  nc.put_att("", "best_deployment_departure", b->departure);
  nc.put_att("", "best_deployment_arrival", b->arrival);
  nc.put_att("", "best_deployment_time_to_target", b->time_to_target_s);
  nc.put_att("", "best_deployment_velocity_gain", b->velocity_gain);
  nc.put_att("", "best_deployment_candidates", double(b->candidates));
}

std::optional<BestDeployment> read_best_deployment(const NcFile& nc) {
  if (!nc.number_att("", "best_deployment_x")) return std::nullopt;
  BestDeployment b;
  b.i = static_cast<int>(required_global_number(nc, "best_deployment_i"));
  b.j = static_cast<int>(required_global_number(nc, "best_deployment_j"));
  b.x_m = required_global_number(nc, "best_deployment_x");
  b.y_m = required_global_number(nc, "best_deployment_y");
  b.departure = required_global_number(nc, "best_deployment_departure");
  b.arrival = required_global_number(nc, "best_deployment_arrival");
  b.time_to_target_s = required_global_number(nc, "best_deployment_time_to_target");
  b.velocity_gain = nc.number_att("", "best_deployment_velocity_gain").value_or(NAN);
  b.candidates = static_cast<std::size_t>(required_global_number(nc, "best_deployment_candidates"));
  return b;
}

// A map layer is a (y, x) variable with its description in attributes, so that maps.nc reads
// back into the same layers whatever products it holds.
constexpr const char* kLayerAttribute = "tideplan_map_layer";  // "utc_time" or "quantity"
constexpr const char* kRasterTitle = "tideplan_raster_title";  // absent: no GeoTIFF
constexpr const char* kRamp = "tideplan_colour_ramp";          // "sequential" or "diverging"
constexpr const char* kGridVariable = "deploy_time";           // always present; georeferences the grid

void define_layer(NcFile& nc, const MapLayer& l) {
  const bool time = l.kind == LayerValues::utc_time;
  define(nc, l.name, time ? NC_DOUBLE : NC_FLOAT, {"y", "x"}, l.long_name, time ? kArtefactTimeUnits : l.units, true);
  nc.put_att(l.name, kLayerAttribute, time ? "utc_time" : "quantity");
  if (!l.raster_title.empty()) nc.put_att(l.name, kRasterTitle, l.raster_title);
  nc.put_att(l.name, kRamp, l.ramp == LayerRamp::diverging ? "diverging" : "sequential");
}

MapLayer read_layer(const NcFile& nc, const std::string& var, std::size_t n) {
  MapLayer l;
  l.name = var;
  l.kind = nc.text_att(var, kLayerAttribute) == "utc_time" ? LayerValues::utc_time : LayerValues::quantity;
  l.long_name = nc.text_att(var, "long_name").value_or("");
  if (l.kind == LayerValues::quantity) l.units = nc.text_att(var, "units").value_or("");
  l.raster_title = nc.text_att(var, kRasterTitle).value_or("");
  l.ramp = nc.text_att(var, kRamp) == "diverging" ? LayerRamp::diverging : LayerRamp::sequential;
  l.values = nc.read_doubles(var);
  if (l.values.size() != n) nc.fail("variable '" + var + "' must be (y, x)");
  return l;
}

}  // namespace

void write_maps(const fs::path& path, const MapsArtefact& a, const Provenance& prov) {
  const PlaneGrid& g = a.grid;
  const std::size_t n = g.size();
  const std::size_t ni = a.isochrones.departures.size(), nr = a.rendezvous.size(), nt = a.trajectories.size();
  // Trajectories of a vehicle choosing its speed carry the schedule (energy plans, docs/energy.md).
  bool scheduled = false;
  for (const NamedTrajectory& t : a.trajectories)
    for (const TrajectoryPoint& q : t.path.points) scheduled = scheduled || std::isfinite(q.speed_through_water_mps);
  // Trajectories of a vehicle choosing its travel depth carry the depth profile (docs/depth.md).
  bool profiled = false;
  for (const NamedTrajectory& t : a.trajectories)
    for (const TrajectoryPoint& q : t.path.points) profiled = profiled || std::isfinite(q.depth_m);
  AtomicOutput out(path);
  {
    NcFile nc = NcFile::create(out.temporary());
    Provenance p = prov;
    if (p.title.empty()) p.title = "tideplan deployment and rendezvous maps, optimal trajectories";
    write_global_attributes(nc, p);
    put_target_attributes(nc, a.target);
    nc.put_att("", "vehicle_name", a.vehicle_name);
    nc.put_att("", "vehicle_speed_mps", a.speed_mps);
    put_best_deployment(nc, a.best);
    nc.put_att("", "allowed_departures", intervals_text(a.allowed));
    nc.put_att("", "reachable_cells", double(a.reachable_cells));
    nc.put_att("", "gain_paths_lost", double(a.gain_paths_lost));
    define_plane_axes(nc, g, a.crs_wkt);
    const std::vector<std::string> yx{"y", "x"};
    for (const MapLayer& l : a.layers) define_layer(nc, l);

    if (ni > 0) {
      define_time_axis(nc, "isochrone", ni, "departure time of the isochrones");
      nc.define_dim("isochrone_level", a.isochrones.levels_s.size());
      define(nc, "isochrone_level", NC_DOUBLE, {"isochrone_level"}, "isochrone contour levels of isochrone_value", "s", false);
      define(nc, "isochrone_value", NC_FLOAT, {"isochrone", "y", "x"}, "least time to the target when leaving at the isochrone's departure time", "s", true);
    }
    if (nr > 0) {
      std::vector<std::string> names;
      for (const auto& r : a.rendezvous) names.push_back(r.plan + "/" + r.follower);
      nc.define_dim("rendezvous", nr);
      nc.define_dim("rendezvous_name_length", max_name(names));
      nc.define_var("rendezvous_name", NC_CHAR, {"rendezvous", "rendezvous_name_length"});
      nc.put_att("rendezvous_name", "long_name", "rendezvous plan / follower vehicle");
      const std::vector<std::string> r1{"rendezvous"}, ryx{"rendezvous", "y", "x"};
      define(nc, "rendezvous_plan", NC_INT, r1, "index of the rendezvous plan in the scenario (from 0)", "", false);
      define(nc, "rendezvous_mode", NC_INT, r1, "the follower's departure rule in the scenario", "", false);
      flags(nc, "rendezvous_mode", {0, 1}, "same_departure free_departure");
      define(nc, "rendezvous_leader_departure", NC_DOUBLE, r1, "leader departure time t1", kArtefactTimeUnits, false);
      define(nc, "rendezvous_leader_arrival", NC_DOUBLE, r1, "leader arrival time A1 = t1 + V1 (missing when the leader cannot reach the target)", kArtefactTimeUnits, false);
      define(nc, "rendezvous_leader_x", NC_DOUBLE, r1, "leader start x", "m", false);
      define(nc, "rendezvous_leader_y", NC_DOUBLE, r1, "leader start y", "m", false);
      define(nc, "rendezvous_leader_speed", NC_DOUBLE, r1, "leader speed through the water", "m s-1", false);
      define(nc, "rendezvous_follower_speed", NC_DOUBLE, r1, "follower speed through the water", "m s-1", false);
      define(nc, "rendezvous_band_width", NC_DOUBLE, r1, "band half-width eps", "s", false);
      define(nc, "rendezvous_same_mismatch", NC_FLOAT, ryx, "arrival mismatch Vf(t1, x) - V1 when leaving with the leader (0 level = rendezvous level set)", "s", true);
      define(nc, "rendezvous_band", NC_UBYTE, ryx, "1 where |rendezvous_same_mismatch| <= rendezvous_band_width", "", true);
      flags(nc, "rendezvous_band", {0, 1}, "outside inside");
      define(nc, "rendezvous_departure", NC_DOUBLE, ryx, "free departure time t_r matching the leader's arrival (earliest of equals)", kArtefactTimeUnits, true);
      define(nc, "rendezvous_residual", NC_FLOAT, ryx, "arrival mismatch t_r + Vf(t_r, x) - A1 (> 0: late)", "s", true);
      define(nc, "rendezvous_feasible", NC_UBYTE, ryx, "1 where |rendezvous_residual| <= rendezvous_band_width", "", true);
      flags(nc, "rendezvous_feasible", {0, 1}, "infeasible feasible");
      nc.end_definitions();
      put_text(nc, "rendezvous_name", names, max_name(names));
      nc.check(nc_redef(nc.id()), "re-entering define mode");
    }
    if (nt > 0) {
      std::vector<std::string> names;
      std::size_t points = 1;
      for (const auto& t : a.trajectories) {
        names.push_back(t.name);
        points = std::max(points, t.path.points.size());
      }
      nc.define_dim("trajectory", nt);
      nc.define_dim("trajectory_point", points);
      nc.define_dim("trajectory_name_length", max_name(names));
      nc.define_var("trajectory_name", NC_CHAR, {"trajectory", "trajectory_name_length"});
      nc.put_att("trajectory_name", "long_name", "rendezvous plan / vehicle");
      nc.put_att("trajectory_name", "cf_role", "trajectory_id");
      // CF discrete sampling geometry: trajectories as an incomplete multidimensional array.
      nc.put_att("", "featureType", "trajectory");
      const std::vector<std::string> t1{"trajectory"}, tp{"trajectory", "trajectory_point"};
      define(nc, "trajectory_plan", NC_INT, t1, "index of the rendezvous plan in the scenario (from 0)", "", false);
      define(nc, "trajectory_role", NC_INT, t1, "role of the vehicle", "", false);
      flags(nc, "trajectory_role", {0, 1}, "leader follower");
      define(nc, "trajectory_status", NC_INT, t1, "outcome of the integration", "", false);
      flags(nc, "trajectory_status", {0, 1, 2}, "reached unreachable lost");
      define(nc, "trajectory_speed", NC_DOUBLE, t1, "vehicle speed through the water", "m s-1", false);
      define(nc, "trajectory_departure", NC_DOUBLE, t1, "departure time", kArtefactTimeUnits, false);
      define(nc, "trajectory_arrival", NC_DOUBLE, t1, "arrival time at the target disc (missing unless reached)", kArtefactTimeUnits, false);
      define(nc, "trajectory_expected_time", NC_FLOAT, t1, "V at the departure (missing when unreachable)", "s", false);
      define(nc, "trajectory_length", NC_FLOAT, t1, "path length over ground", "m", false);
      define(nc, "trajectory_mismatch", NC_FLOAT, t1, "arrival minus the plan leader's arrival (missing for leaders)", "s", false);
      define(nc, "trajectory_points", NC_INT, t1, "number of valid points", "", false);
      define(nc, "trajectory_time", NC_DOUBLE, tp, "time at the point", kArtefactTimeUnits, false);
      define(nc, "trajectory_x", NC_DOUBLE, tp, "x of the point", "m", false);
      define(nc, "trajectory_y", NC_DOUBLE, tp, "y of the point", "m", false);
      define(nc, "trajectory_heading", NC_FLOAT, tp, "vehicle heading through the water, clockwise from grid north", "degree", false);
      define(nc, "trajectory_speed_over_ground", NC_FLOAT, tp, "speed over ground", "m s-1", false);
      define(nc, "trajectory_path_length", NC_FLOAT, tp, "distance over ground travelled", "m", false);
      if (scheduled) {  // a vehicle choosing its speed: its schedule (energy plans)
        define(nc, "trajectory_speed_through_water", NC_FLOAT, tp,
               "speed through the water from the point (missing: the trajectory's constant speed)", "m s-1", false);
        define(nc, "trajectory_energy_used", NC_FLOAT, tp, "energy used so far (missing: not planned for energy)", "J", false);
      }
      if (profiled)  // a vehicle choosing its travel depth: its depth profile
        define(nc, "trajectory_depth", NC_FLOAT, tp,
               "travel depth below the surface held from the point (missing: not planned for depth)", "m", false);
      nc.put_att("trajectory_x", "standard_name", "projection_x_coordinate");
      nc.put_att("trajectory_y", "standard_name", "projection_y_coordinate");
      for (const char* v : {"trajectory_heading", "trajectory_speed_over_ground", "trajectory_path_length"}) {
        nc.put_att(v, "coordinates", "trajectory_time trajectory_x trajectory_y");
        attach_grid_mapping(nc, v);
      }
      nc.end_definitions();
      put_text(nc, "trajectory_name", names, max_name(names));
      nc.check(nc_redef(nc.id()), "re-entering define mode");
    }
    if (a.mission) define_mission_schedules(nc, *a.mission);
    if (a.ensemble) define_ensemble_summary(nc, *a.ensemble);
    if (a.energy) define_energy_plan(nc, *a.energy);
    if (a.depth) define_depth_summary(nc, *a.depth);
    if (a.depth_by_departure) {
      define_time_axis(nc, "depth_departure", a.depth_by_departure->departures.size(), "departure time of depth_at_each_departure");
      define(nc, "depth_at_each_departure", NC_FLOAT, {"depth_departure", "y", "x"},
             "travel depth to dive to when leaving at the departure (travel depths, docs/depth.md)", "m", true);
    }
    nc.end_definitions();
    write_plane_axes(nc, g);
    if (a.depth_by_departure) {
      nc.write("depth_departure", a.depth_by_departure->departures.data());
      nc.write("depth_at_each_departure", a.depth_by_departure->depth_m.data());
    }

    for (const MapLayer& l : a.layers) {
      if (l.values.size() != n) throw std::logic_error("write_maps: layer '" + l.name + "' is not (y, x)");
      nc.write(l.name, l.values.data());
    }

    if (ni > 0) {
      nc.write("isochrone", a.isochrones.departures.data());
      nc.write("isochrone_level", a.isochrones.levels_s.data());
      nc.write("isochrone_value", a.isochrones.value_s.data());
    }
    if (nr > 0) {
      std::vector<int> plan(nr), mode(nr);
      std::vector<double> t1(nr), a1(nr), lx(nr), ly(nr), ls(nr), fs(nr), band(nr);
      std::vector<float> same(nr * n), residual(nr * n);
      std::vector<double> tr(nr * n);
      std::vector<std::uint8_t> in_band(nr * n), feasible(nr * n);
      for (std::size_t k = 0; k < nr; ++k) {
        const RendezvousPair& r = a.rendezvous[k];
        plan[k] = r.plan_index;
        mode[k] = r.free_departure;
        t1[k] = r.maps.leader_departure;
        a1[k] = r.leader_reachable ? r.maps.leader_arrival : kNaN;
        lx[k] = r.leader_x_m;
        ly[k] = r.leader_y_m;
        ls[k] = r.leader_speed_mps;
        fs[k] = r.follower_speed_mps;
        band[k] = r.maps.band_s;
        const bool have = r.leader_reachable && r.maps.same_departure_mismatch_s.size() == n;
        for (std::size_t p = 0; p < n; ++p) {
          same[k * n + p] = have ? r.maps.same_departure_mismatch_s[p] : NAN;
          in_band[k * n + p] = have ? r.maps.band[p] : 0;
          tr[k * n + p] = have ? r.maps.free_departure[p] : kNaN;
          residual[k * n + p] = have ? r.maps.free_residual_s[p] : NAN;
          feasible[k * n + p] = have ? r.maps.free_feasible[p] : 0;
        }
      }
      nc.write("rendezvous_plan", plan.data());
      nc.write("rendezvous_mode", mode.data());
      nc.write("rendezvous_leader_departure", t1.data());
      nc.write("rendezvous_leader_arrival", a1.data());
      nc.write("rendezvous_leader_x", lx.data());
      nc.write("rendezvous_leader_y", ly.data());
      nc.write("rendezvous_leader_speed", ls.data());
      nc.write("rendezvous_follower_speed", fs.data());
      nc.write("rendezvous_band_width", band.data());
      nc.write("rendezvous_same_mismatch", same.data());
      nc.write("rendezvous_band", in_band.data());
      nc.write("rendezvous_departure", tr.data());
      nc.write("rendezvous_residual", residual.data());
      nc.write("rendezvous_feasible", feasible.data());
    }
    if (nt > 0) {
      std::size_t np = 1;
      for (const auto& t : a.trajectories) np = std::max(np, t.path.points.size());
      std::vector<int> plan(nt), role(nt), status(nt), count(nt);
      std::vector<double> speed(nt), dep(nt), arr(nt);
      std::vector<float> expected(nt), length(nt), mismatch(nt);
      std::vector<double> time(nt * np, kNaN), xs(nt * np, kNaN), ys(nt * np, kNaN);
      std::vector<float> heading(nt * np, NAN), sog(nt * np, NAN), s(nt * np, NAN), stw(nt * np, NAN), used(nt * np, NAN),
          depth(nt * np, NAN);
      for (std::size_t k = 0; k < nt; ++k) {
        const NamedTrajectory& t = a.trajectories[k];
        const Trajectory& pth = t.path;
        plan[k] = t.plan_index;
        role[k] = static_cast<int>(t.role);
        status[k] = static_cast<int>(pth.status);
        count[k] = static_cast<int>(pth.points.size());
        speed[k] = t.speed_mps;
        dep[k] = pth.departure;
        const bool reached = pth.status == TrajectoryStatus::reached;
        arr[k] = reached ? pth.arrival : kNaN;
        expected[k] = pth.status == TrajectoryStatus::unreachable ? NAN : static_cast<float>(pth.expected_time_s);
        length[k] = reached ? static_cast<float>(pth.path_length_m) : NAN;
        mismatch[k] = static_cast<float>(t.mismatch_s);
        for (std::size_t q = 0; q < pth.points.size(); ++q) {
          const TrajectoryPoint& pt = pth.points[q];
          time[k * np + q] = pt.time;
          xs[k * np + q] = pt.x_m;
          ys[k * np + q] = pt.y_m;
          heading[k * np + q] = static_cast<float>(pt.heading_deg);
          sog[k * np + q] = static_cast<float>(pt.speed_over_ground_mps);
          s[k * np + q] = static_cast<float>(pt.path_length_m);
          stw[k * np + q] = static_cast<float>(pt.speed_through_water_mps);
          used[k * np + q] = static_cast<float>(pt.energy_used_j);
          depth[k * np + q] = static_cast<float>(pt.depth_m);
        }
      }
      nc.write("trajectory_plan", plan.data());
      nc.write("trajectory_role", role.data());
      nc.write("trajectory_status", status.data());
      nc.write("trajectory_points", count.data());
      nc.write("trajectory_speed", speed.data());
      nc.write("trajectory_departure", dep.data());
      nc.write("trajectory_arrival", arr.data());
      nc.write("trajectory_expected_time", expected.data());
      nc.write("trajectory_length", length.data());
      nc.write("trajectory_mismatch", mismatch.data());
      nc.write("trajectory_time", time.data());
      nc.write("trajectory_x", xs.data());
      nc.write("trajectory_y", ys.data());
      nc.write("trajectory_heading", heading.data());
      nc.write("trajectory_speed_over_ground", sog.data());
      nc.write("trajectory_path_length", s.data());
      if (scheduled) {
        nc.write("trajectory_speed_through_water", stw.data());
        nc.write("trajectory_energy_used", used.data());
      }
      if (profiled) nc.write("trajectory_depth", depth.data());
    }
    if (a.mission) write_mission_schedules(nc, *a.mission);
    if (a.ensemble) write_ensemble_summary(nc, *a.ensemble);
    nc.close();
  }
  out.commit();
}

std::vector<std::string> map_layer_raster_names(const fs::path& path) {
  std::vector<std::string> out;
  if (!fs::exists(path)) return out;
  const NcFile nc = NcFile::open(path);
  for (const std::string& var : nc.var_names())
    if (nc.text_att(var, kLayerAttribute) && nc.text_att(var, kRasterTitle)) out.push_back(var + ".tif");
  return out;
}

MapsArtefact read_maps(const fs::path& path) {
  const NcFile nc = NcFile::open(path);
  MapsArtefact a;
  bool flipped;
  a.grid = read_plane_axes(nc, flipped, a.crs_wkt, kGridVariable);
  if (flipped) nc.fail("coordinate 'y' must increase in maps.nc");
  const PlaneGrid& g = a.grid;
  const std::size_t n = g.size();
  a.target = read_target_attributes(nc);
  a.vehicle_name = nc.text_att("", "vehicle_name").value_or("");
  a.speed_mps = required_global_number(nc, "vehicle_speed_mps");
  a.best = read_best_deployment(nc);
  a.reachable_cells = static_cast<std::size_t>(required_global_number(nc, "reachable_cells"));
  a.gain_paths_lost = static_cast<std::size_t>(required_global_number(nc, "gain_paths_lost"));
  for (const std::string& var : nc.var_names())
    if (nc.text_att(var, kLayerAttribute)) a.layers.push_back(read_layer(nc, var, n));
  if (!a.layer(kGridVariable)) nc.fail("no map layer '" + std::string(kGridVariable) + "' (expected a maps.nc from tideplan-derive)");

  a.isochrones.grid = g;
  if (nc.has_var("isochrone_value")) {
    a.isochrones.departures = read_cf_times(nc, "isochrone");
    a.isochrones.levels_s = nc.read_doubles("isochrone_level");
    a.isochrones.value_s = nc.read_floats("isochrone_value");
  }
  if (nc.has_var("rendezvous_name")) {
    const auto names = get_text(nc, "rendezvous_name");
    const auto plan = nc.read_doubles("rendezvous_plan"), mode = nc.read_doubles("rendezvous_mode");
    const auto t1 = nc.read_doubles("rendezvous_leader_departure"), a1 = nc.read_doubles("rendezvous_leader_arrival");
    const auto lx = nc.read_doubles("rendezvous_leader_x"), ly = nc.read_doubles("rendezvous_leader_y");
    const auto ls = nc.read_doubles("rendezvous_leader_speed"), fs = nc.read_doubles("rendezvous_follower_speed");
    const auto band = nc.read_doubles("rendezvous_band_width");
    const auto same = nc.read_floats("rendezvous_same_mismatch"), residual = nc.read_floats("rendezvous_residual");
    const auto tr = nc.read_doubles("rendezvous_departure");
    const auto in_band = nc.read_bytes("rendezvous_band"), feasible = nc.read_bytes("rendezvous_feasible");
    for (std::size_t k = 0; k < names.size(); ++k) {
      RendezvousPair r;
      const auto slash = names[k].find('/');
      r.plan = names[k].substr(0, slash);
      r.follower = slash == std::string::npos ? "" : names[k].substr(slash + 1);
      r.plan_index = static_cast<int>(plan[k]);
      r.free_departure = mode[k] != 0;
      r.leader_x_m = lx[k];
      r.leader_y_m = ly[k];
      r.leader_speed_mps = ls[k];
      r.follower_speed_mps = fs[k];
      r.leader_reachable = !std::isnan(a1[k]);
      r.maps.leader_departure = t1[k];
      r.maps.leader_arrival = a1[k];
      r.maps.band_s = band[k];
      r.maps.same_departure_mismatch_s.assign(same.begin() + k * n, same.begin() + (k + 1) * n);
      r.maps.band.assign(in_band.begin() + k * n, in_band.begin() + (k + 1) * n);
      r.maps.free_departure.assign(tr.begin() + k * n, tr.begin() + (k + 1) * n);
      r.maps.free_residual_s.assign(residual.begin() + k * n, residual.begin() + (k + 1) * n);
      r.maps.free_feasible.assign(feasible.begin() + k * n, feasible.begin() + (k + 1) * n);
      a.rendezvous.push_back(std::move(r));
    }
  }
  if (nc.has_var("trajectory_name")) {
    const auto names = get_text(nc, "trajectory_name");
    const std::size_t np = nc.dim_length("trajectory_point");
    const auto plan = nc.read_doubles("trajectory_plan"), role = nc.read_doubles("trajectory_role");
    const auto status = nc.read_doubles("trajectory_status"), count = nc.read_doubles("trajectory_points");
    const auto speed = nc.read_doubles("trajectory_speed"), dep = nc.read_doubles("trajectory_departure");
    const auto arr = nc.read_doubles("trajectory_arrival"), expected = nc.read_doubles("trajectory_expected_time");
    const auto length = nc.read_doubles("trajectory_length"), mismatch = nc.read_doubles("trajectory_mismatch");
    const auto time = nc.read_doubles("trajectory_time"), xs = nc.read_doubles("trajectory_x");
    const auto ys = nc.read_doubles("trajectory_y"), heading = nc.read_doubles("trajectory_heading");
    const auto sog = nc.read_doubles("trajectory_speed_over_ground"), s = nc.read_doubles("trajectory_path_length");
    const bool scheduled = nc.has_var("trajectory_speed_through_water");
    const auto stw = scheduled ? nc.read_doubles("trajectory_speed_through_water") : std::vector<double>{};
    const auto used = scheduled ? nc.read_doubles("trajectory_energy_used") : std::vector<double>{};
    const auto depth = nc.has_var("trajectory_depth") ? nc.read_doubles("trajectory_depth") : std::vector<double>{};
    for (std::size_t k = 0; k < names.size(); ++k) {
      NamedTrajectory t;
      t.name = names[k];
      t.plan_index = static_cast<int>(plan[k]);
      t.role = role[k] == 0 ? TrajectoryRole::leader : TrajectoryRole::follower;
      t.speed_mps = speed[k];
      t.mismatch_s = mismatch[k];
      t.path.status = static_cast<TrajectoryStatus>(static_cast<int>(status[k]));
      t.path.departure = dep[k];
      t.path.arrival = arr[k];
      t.path.expected_time_s = expected[k];
      t.path.path_length_m = length[k];
      for (std::size_t q = 0; q < static_cast<std::size_t>(count[k]) && q < np; ++q) {
        const std::size_t i = k * np + q;
        t.path.points.push_back({time[i], xs[i], ys[i], heading[i], sog[i], s[i]});
        if (!stw.empty()) t.path.points.back().speed_through_water_mps = stw[i], t.path.points.back().energy_used_j = used[i];
        if (!depth.empty()) t.path.points.back().depth_m = depth[i];
      }
      a.trajectories.push_back(std::move(t));
    }
  }
  a.mission = read_mission_schedules(nc);
  a.ensemble = read_ensemble_summary(nc);
  a.energy = read_energy_plan(nc);
  a.depth = read_depth_summary(nc);
  if (nc.has_var("depth_at_each_departure")) {
    DepthByDeparture d;
    d.departures = read_cf_times(nc, "depth_departure");
    d.depth_m = nc.read_floats("depth_at_each_departure");
    if (d.depth_m.size() != d.departures.size() * n) nc.fail("variable 'depth_at_each_departure' must be (depth_departure, y, x)");
    a.depth_by_departure = std::move(d);
  }
  return a;
}

}  // namespace tideplan
