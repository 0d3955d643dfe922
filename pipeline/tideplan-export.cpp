// Stage: value.nc + flow.nc + maps.nc -> the products for GIS analysts and operators:
// Cloud-Optimized GeoTIFFs with QGIS styles, tideplan.gpkg, waypoint CSV/KML per trajectory,
// export.json (best deployment, rendezvous plans, provenance) and the PNG figures
// (docs/artefacts.md, "Exports").
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "core/errors.hpp"
#include "io/atomic_output.hpp"
#include "io/child_process.hpp"
#include "io/export_provenance.hpp"
#include "io/export_summary.hpp"
#include "io/flow_artefact.hpp"
#include "io/geopackage_writer.hpp"
#include "io/log.hpp"
#include "io/polygon_raster.hpp"
#include "io/product_rasters.hpp"
#include "io/value_artefact.hpp"
#include "io/waypoint_files.hpp"
#include "pipeline/stage/stage_main.hpp"
#include "planners/best_deployment.hpp"
#include "planners/trajectory.hpp"

using namespace tideplan;
namespace fs = std::filesystem;

namespace {

// value.tif is the main vehicle's V; every other vehicle of a rendezvous plan has its own,
// value_<name>.tif, the V of its speed.
std::vector<RendezvousFollower> other_vehicles(const Scenario& s) {
  std::vector<RendezvousFollower> out;
  for (const auto& plan : s.rendezvous)
    for (const auto& fo : plan.followers) {
      const bool seen = std::any_of(out.begin(), out.end(), [&](const auto& o) { return o.name == fo.name; });
      if (!seen && fo.name != s.vehicle.name) out.push_back(fo);
    }
  return out;
}

std::string value_file(const std::string& vehicle) { return "value_" + file_name_part(vehicle) + ".tif"; }

std::vector<std::string> raster_names(const Scenario& s) {
  std::vector<std::string> out{"value.tif", "deploy_time.tif", "time_to_target.tif", "arrival_time.tif",
                               "velocity_gain.tif"};
  for (const auto& vehicle : other_vehicles(s)) out.push_back(value_file(vehicle.name));
  for (const auto& plan : s.rendezvous)
    for (const auto& fo : plan.followers)
      for (const char* kind : {"_band.tif", "_tr.tif"}) out.push_back(file_stem(plan.name, fo.name) + kind);
  return out;
}

void write_raster(const fs::path& dir, ProductRaster p, const RasterMetadata& provenance) {
  for (const auto& [k, v] : provenance) p.raster.metadata[k] = v;
  write_cloud_optimized_geotiff(dir / p.file, p.raster);
  write_qgis_style(dir / p.file, p.style);
}

// The best deployment's own optimal path, for the figures and the vehicle team.
NamedTrajectory deployment_path(const BestDeployment& b, const ValueFunction& v, const FlowField& flow,
                                const TargetDisc& target, const Scenario& s) {
  const ValueSampler value(v);
  const CurrentSampler current(flow);
  NamedTrajectory t;
  t.name = "deployment/" + s.vehicle.name;
  t.role = TrajectoryRole::leader;
  t.speed_mps = s.vehicle.speed_mps;
  t.mismatch_s = NAN;
  t.path = optimal_trajectory(value, current, target, b.departure, b.x_m, b.y_m);
  return t;
}

void run_figures(const Scenario& s) {
  const fs::path script = ScenarioFile::default_defaults_path().parent_path().parent_path() /
                          "scripts" / "report" / "make_figures.py";
  // An argument vector, not a command line: a quote or `;` in the work folder stays text.
  const std::vector<std::string> argv{"/usr/bin/python3", script.string(), s.work_dir.string()};
  Log::info("figures: " + shown_command(argv));
  const int st = run_program(argv);
  if (st != 0) throw std::runtime_error("figures: " + script.string() + " failed (status " + std::to_string(st) + ")");
}

void run(const StageContext& ctx) {
  const Scenario& s = ctx.scenario;
  const fs::path dir = s.work_dir;
  const ValueArtefact values = read_values(s.artefact("value.nc"));
  const FlowField flow = read_flow(s.artefact("flow.nc"));
  const MapsArtefact maps = read_maps(s.artefact("maps.nc"));
  const ValueFunction& main = values.by_speed.front();
  if (!maps.grid.same_as(main.grid) || !flow.grid.same_as(main.grid))
    throw InputError(s.artefact("maps.nc").string() + ": grid differs from value.nc or flow.nc (rerun tideplan-derive)");
  const ExportProvenance prov = export_provenance(s, main.departures, main.horizon_end, s.artefact("flow.nc").string());
  const RasterMetadata meta = prov.metadata();
  const UtcSeconds origin = main.departures.front();

  write_raster(dir, value_raster("value.tif", main, values.crs_wkt), meta);
  for (const auto& vehicle : other_vehicles(s)) {
    const ValueFunction* v = values.for_speed(vehicle.speed_mps);
    if (!v)
      throw InputError(s.artefact("value.nc").string() + ": no value function for vehicle '" + vehicle.name +
                       "' at " + std::to_string(vehicle.speed_mps) + " m/s (rerun tideplan-solve)");
    write_raster(dir, value_raster(value_file(vehicle.name), *v, values.crs_wkt), meta);
  }
  for (auto& p : deployment_rasters(maps, origin)) write_raster(dir, std::move(p), meta);
  for (auto& p : rendezvous_rasters(maps, origin)) write_raster(dir, std::move(p), meta);
  Log::info("wrote the GeoTIFFs and their QGIS styles");

  std::vector<std::uint8_t> candidate;
  if (!s.deployment.candidate_area.empty())
    candidate = rasterize_polygons(s.deployment.candidate_area, maps.grid, maps.crs_wkt, "deployment.candidate_area");
  const auto best = best_deployment(maps.deployment, maps.target, candidate);

  VectorProducts v;
  v.grid = maps.grid;
  v.crs_wkt = maps.crs_wkt;
  v.target = maps.target;
  v.vehicle_name = s.vehicle.name;
  v.trajectories = maps.trajectories;
  if (best) {
    v.trajectories.insert(v.trajectories.begin(), deployment_path(*best, main, flow, maps.target, s));
    v.departures.push_back({"best deployment", "deployment", best->x_m, best->y_m, best->departure, s.vehicle.name});
  }
  for (const NamedTrajectory& t : maps.trajectories)
    if (!t.path.points.empty())
      v.departures.push_back({t.name, t.role == TrajectoryRole::leader ? "leader" : "follower", t.path.points[0].x_m,
                              t.path.points[0].y_m, t.path.departure, t.name.substr(t.name.find('/') + 1)});
  if (!maps.isochrones.departures.empty()) v.isochrones = &maps.isochrones;
  for (const auto& r : maps.rendezvous) v.rendezvous.push_back(&r);
  std::vector<std::uint8_t> land;
  flow.obstacles_at(origin, land);
  v.land = land;
  v.provenance = meta;
  write_geopackage(s.artefact("tideplan.gpkg"), v);
  Log::info("wrote " + s.artefact("tideplan.gpkg").string() + " (" + std::to_string(v.trajectories.size()) +
            " trajectories)");

  const Projection projection(maps.crs_wkt);
  fs::create_directories(dir / "waypoints");
  for (const NamedTrajectory& t : v.trajectories) {
    if (t.path.points.empty()) continue;
    const std::string stem = file_stem(t.name.substr(0, t.name.find('/')), t.name.substr(t.name.find('/') + 1));
    write_waypoints_csv(dir / "waypoints" / (stem + ".csv"), t, projection);
    write_waypoints_kml(dir / "waypoints" / (stem + ".kml"), t, projection);
  }

  write_export_summary(s.artefact("export.json"), s, prov, maps, best, v.trajectories, raster_names(s));
  if (s.exports.figures) run_figures(s);
}

StageFiles files(const Scenario& s) {
  StageFiles io{{s.artefact("value.nc"), s.artefact("flow.nc"), s.artefact("maps.nc")}, {}};
  if (!s.deployment.candidate_area.empty()) io.inputs.push_back(s.deployment.candidate_area);
  for (const auto& n : raster_names(s)) {
    io.outputs.push_back(s.artefact(n));
    io.outputs.push_back(s.artefact(fs::path(n).replace_extension(".qml").string()));
  }
  io.outputs.push_back(s.artefact("tideplan.gpkg"));
  io.outputs.push_back(s.artefact("export.json"));
  if (s.exports.figures) io.outputs.push_back(s.artefact("figures/time_to_target.png"));
  return io;
}

}  // namespace

int main(int argc, char** argv) {
  return run_stage(argc, argv, {"tideplan-export",
                                "GeoTIFFs, GeoPackage, waypoints, export.json and figures from value.nc, flow.nc and maps.nc",
                                nullptr, run, files});
}
