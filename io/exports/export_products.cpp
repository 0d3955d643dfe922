#include "io/exports/export_products.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <limits>
#include <memory>
#include <optional>

#include "core/errors.hpp"
#include "io/artefacts/artefact_names.hpp"
#include "io/child_process.hpp"
#include "io/exports/export_project.hpp"
#include "io/exports/export_provenance.hpp"
#include "io/exports/export_summary.hpp"
#include "io/exports/geopackage_writer.hpp"
#include "io/exports/product_rasters.hpp"
#include "io/exports/waypoint_files.hpp"
#include "io/log.hpp"

namespace fs = std::filesystem;

namespace tideplan {
namespace {

// Every vehicle of a rendezvous plan other than the main one has its own V raster.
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

WrittenRaster write_raster(const fs::path& dir, ProductRaster p, const RasterMetadata& provenance,
                           const std::vector<UtcSeconds>& departures = {}) {
  for (const auto& [k, v] : provenance) p.raster.metadata[k] = v;
  // Times in hours since TIME_ORIGIN get clock-time legends; a band's eps labels its mask.
  const auto origin = p.raster.metadata.find("TIME_ORIGIN");
  if (origin != p.raster.metadata.end()) p.style.time_origin = parse_iso8601(origin->second).value_or(p.style.time_origin);
  // A diverging legend spans the data's own range, not one made symmetric about 0: the gain's
  // classes then stop where the data stop.
  if (p.style.ramp == ColourRamp::diverging) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (float v : p.raster.bands.front().values)
      if (std::isfinite(v)) lo = std::min<double>(lo, v), hi = std::max<double>(hi, v);
    if (lo < hi) p.style.min = lo, p.style.max = hi;
  }
  const auto band = p.raster.metadata.find("BAND_S");
  if (band != p.raster.metadata.end()) p.style.band_s = std::atof(band->second.c_str());
  write_cloud_optimized_geotiff(dir / p.file, p.raster);
  write_qgis_style(dir / p.file, p.style);
  return {p.file, p.raster.bands.front().description, p.style, departures};
}

// Every raster, written two at a time (they are independent files; GDAL's error handler and
// the log are thread-safe): the three value rasters of 73 bands took 0.2-0.3 s each of the
// export's 0.75 s of GeoTIFFs one after another. In the listed order in the result.
std::vector<WrittenRaster> write_rasters(const Scenario& s, const ValueArtefact& values, const MapsArtefact& maps,
                                         const RasterMetadata& meta) {
  const ValueFunction& main = values.by_speed.front();
  const UtcSeconds origin = main.departures.front();
  struct Job {
    ProductRaster product;
    std::vector<UtcSeconds> departures;
  };
  std::vector<Job> jobs;
  jobs.push_back({value_raster("value.tif", main, values.crs_wkt), main.departures});
  for (const auto& vehicle : other_vehicles(s)) {
    const ValueFunction* v = values.for_speed(vehicle.speed_mps);
    if (!v)
      throw InputError(s.artefact(artefacts::kValue).string() + ": no value function for vehicle '" + vehicle.name +
                       "' at " + std::to_string(vehicle.speed_mps) + " m/s (rerun tideplan-solve)");
    jobs.push_back({value_raster(value_file(vehicle.name), *v, values.crs_wkt), v->departures});
  }
  for (auto& p : map_layer_rasters(maps, origin)) jobs.push_back({std::move(p), {}});
  for (auto& p : rendezvous_rasters(maps, origin)) jobs.push_back({std::move(p), {}});
  for (auto& p : depth_rasters(maps)) jobs.push_back({std::move(p), maps.depth_by_departure->departures});
  std::vector<WrittenRaster> out(jobs.size());
  std::vector<std::exception_ptr> failed(jobs.size());
  // Two at most (OMP_NUM_THREADS=1 keeps one): the value rasters are the long ones, and a third
  // thread would only wait for GDAL's own locks.
#pragma omp parallel for schedule(dynamic, 1) num_threads(std::min(2, omp_get_max_threads()))
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    try {
      out[k] = write_raster(s.work_dir, std::move(jobs[k].product), meta, jobs[k].departures);
    } catch (...) {
      failed[k] = std::current_exception();
    }
  }
  for (const std::exception_ptr& e : failed)
    if (e) std::rethrow_exception(e);  // the first listed, as one after another
  Log::info("wrote the GeoTIFFs and their QGIS styles");
  return out;
}

// The vector layers: every trajectory of maps.nc, the departure points, isochrones,
// rendezvous sets and the land at the window start.
VectorProducts write_vectors(const Scenario& s, const FlowField& flow, const MapsArtefact& maps, UtcSeconds origin,
                             const RasterMetadata& meta) {
  VectorProducts v;
  v.grid = maps.grid;
  v.crs_wkt = maps.crs_wkt;
  v.target = maps.target;
  v.vehicle_name = maps.vehicle_name;
  v.trajectories = maps.trajectories;
  if (maps.best)
    v.departures.push_back({"best deployment", "deployment", maps.best->x_m, maps.best->y_m, maps.best->departure,
                            maps.vehicle_name});
  for (const NamedTrajectory& t : maps.trajectories)
    if (t.plan_index >= 0 && !t.path.points.empty())
      v.departures.push_back({t.name, t.role == TrajectoryRole::leader ? "leader" : "follower", t.path.points[0].x_m,
                              t.path.points[0].y_m, t.path.departure, t.name.substr(t.name.find('/') + 1)});
  if (!maps.isochrones.departures.empty()) v.isochrones = &maps.isochrones;
  for (const auto& r : maps.rendezvous) v.rendezvous.push_back(&r);
  flow.obstacles_at(origin, v.land);
  if (maps.mission) v.mission = &*maps.mission;
  v.provenance = meta;
  write_geopackage(s.artefact(artefacts::kGeoPackage), v);
  Log::info("wrote " + s.artefact(artefacts::kGeoPackage).string() + " (" + std::to_string(v.trajectories.size()) +
            " trajectories)");
  return v;
}

// The optimal mission's legs as one path for the vehicle ("mission/<vehicle>"): each leg
// ends on a site's disc and the next starts from its centre when the survey ends, so the
// waypoints run through the whole mission in time order. None when a leg was not flown.
std::optional<NamedTrajectory> whole_mission(const MapsArtefact& maps) {
  NamedTrajectory whole;
  const std::string legs = std::string(kOptimalLegsPlan) + "/";
  whole.name = legs + maps.vehicle_name;
  whole.speed_mps = maps.speed_mps;
  whole.mismatch_s = NAN;
  double length = 0;
  for (const NamedTrajectory& t : maps.trajectories) {
    if (t.name.rfind(legs, 0) != 0) continue;
    if (t.path.status != TrajectoryStatus::reached) return std::nullopt;
    if (whole.path.points.empty()) whole.path.departure = t.path.departure;
    for (TrajectoryPoint q : t.path.points) {
      q.path_length_m += length;
      whole.path.points.push_back(q);
    }
    length += t.path.path_length_m;
    whole.path.arrival = t.path.arrival;
  }
  if (whole.path.points.empty()) return std::nullopt;
  whole.path.status = TrajectoryStatus::reached;
  whole.path.path_length_m = length;
  return whole;
}

void write_waypoints(const Scenario& s, const MapsArtefact& maps) {
  const Projection projection(maps.crs_wkt);
  const fs::path dir = s.work_dir / artefacts::kWaypointFolder;
  fs::create_directories(dir);
  std::vector<NamedTrajectory> paths = maps.trajectories;
  if (auto whole = whole_mission(maps)) paths.push_back(std::move(*whole));
  for (const NamedTrajectory& t : paths) {
    if (t.path.points.empty()) continue;
    const std::string stem = file_stem(t.name.substr(0, t.name.find('/')), t.name.substr(t.name.find('/') + 1));
    write_waypoints_csv(dir / (stem + ".csv"), t, projection);
    write_waypoints_kml(dir / (stem + ".kml"), t, projection);
  }
}

// make_figures.py, started before the products are written so that Python's imports (0.4-0.6 s)
// overlap the GeoTIFFs; it reads the products once told to draw (--when-told).
fs::path figures_script() {
  return ScenarioFile::default_defaults_path().parent_path().parent_path() / "scripts" / "report" / "make_figures.py";
}

std::unique_ptr<StartedProgram> start_figures(const Scenario& s) {
  // An argument vector, not a command line: a quote or `;` in the work folder stays text.
  const std::vector<std::string> argv{"/usr/bin/python3", figures_script().string(), "--when-told",
                                      s.work_dir.string()};
  Log::info("figures: " + shown_command(argv));
  return std::make_unique<StartedProgram>(argv);
}

void finish_figures(StartedProgram& figures) {
  figures.tell("draw");
  const int st = figures.wait();
  if (st != 0)
    throw std::runtime_error("figures: " + figures_script().string() + " failed (status " + std::to_string(st) + ")");
}

std::vector<std::string> layer_names(const MapsArtefact& maps) {
  std::vector<std::string> out;
  for (const MapLayer& l : maps.layers)
    if (!l.raster_title.empty()) out.push_back(l.name + ".tif");
  return out;
}

}  // namespace

std::vector<std::string> exported_rasters(const Scenario& s, const std::vector<std::string>& layer_rasters) {
  std::vector<std::string> out{"value.tif"};
  out.insert(out.end(), layer_rasters.begin(), layer_rasters.end());
  for (const auto& vehicle : other_vehicles(s)) out.push_back(value_file(vehicle.name));
  for (const auto& plan : s.rendezvous)
    for (const auto& fo : plan.followers)
      for (const char* kind : {"_band.tif", "_tr.tif"}) out.push_back(file_stem(plan.name, fo.name) + kind);
  if (s.vehicle.depth) out.push_back("depth_by_departure.tif");
  return out;
}

void export_products(const Scenario& s, const ValueArtefact& values, const FlowField& flow, const MapsArtefact& maps) {
  const ValueFunction& main = values.by_speed.front();
  if (!maps.grid.same_as(main.grid) || !flow.grid.same_as(main.grid))
    throw InputError(s.artefact(artefacts::kMaps).string() + ": grid differs from value.nc or flow.nc (rerun tideplan-derive)");
  const std::unique_ptr<StartedProgram> figures = s.exports.figures ? start_figures(s) : nullptr;
  const ExportProvenance prov = export_provenance(s, main.departures, main.horizon_end, s.artefact(artefacts::kFlow).string());
  const RasterMetadata meta = prov.metadata();
  const std::vector<WrittenRaster> rasters = write_rasters(s, values, maps, meta);
  const VectorProducts vectors = write_vectors(s, flow, maps, main.departures.front(), meta);
  write_qgis_project(s.artefact(artefacts::kQgisProject),
                     export_project(prov, vectors, vector_layer_styles(vectors), rasters));
  write_waypoints(s, maps);
  write_export_summary(s.artefact(artefacts::kExportSummary), s, prov, maps, exported_rasters(s, layer_names(maps)));
  if (figures) finish_figures(*figures);
}

}  // namespace tideplan
