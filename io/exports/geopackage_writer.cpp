#include "io/exports/geopackage_writer.hpp"

#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <stdexcept>

#include "io/atomic_output.hpp"
#include "io/exports/geopackage_styles.hpp"
#include "io/gdal_drivers.hpp"
#include "io/exports/mission_stops_layer.hpp"
#include "io/exports/ogr_layer.hpp"
#include "io/exports/raster_contours.hpp"

namespace tideplan {
namespace {

// "50 min", "1 h", "1 h 30 min": an isochrone's level as an analyst reads it on the map.
std::string duration_label(double seconds) {
  const long minutes = std::lround(seconds / 60.0);
  const long h = minutes / 60, m = minutes % 60;
  char text[48];
  if (h == 0) std::snprintf(text, sizeof text, "%ld min", m);
  else if (m == 0) std::snprintf(text, sizeof text, "%ld h", h);
  else std::snprintf(text, sizeof text, "%ld h %ld min", h, m);
  return text;
}

const char* role_name(TrajectoryRole r) { return r == TrajectoryRole::leader ? "leader" : "follower"; }

void write_trajectories(GDALDataset& ds, OGRSpatialReference& srs, const VectorProducts& v) {
  OgrLayer lines(ds, "trajectories", wkbLineString, srs,
              {{"name", OFTString}, {"vehicle", OFTString}, {"plan", OFTString}, {"role", OFTString},
               {"status", OFTString}, {"speed_mps", OFTReal}, {"departure", OFTDateTime}, {"arrival", OFTDateTime},
               {"departure_iso", OFTString}, {"arrival_iso", OFTString}, {"duration_s", OFTReal},
               {"length_m", OFTReal}, {"mismatch_s", OFTReal}});
  OgrLayer points(ds, "trajectory_points", wkbPoint, srs,
               {{"trajectory", OFTString}, {"seq", OFTInteger}, {"time", OFTDateTime}, {"time_iso", OFTString},
                {"heading_deg", OFTReal}, {"speed_over_ground_mps", OFTReal}, {"path_length_m", OFTReal},
                // The speed schedule of a vehicle choosing its speed (energy plans); null otherwise.
                {"speed_through_water_mps", OFTReal}, {"energy_used_wh", OFTReal},
                // The depth profile of a vehicle choosing its travel depth; null otherwise.
                {"depth_m", OFTReal}});
  for (const NamedTrajectory& t : v.trajectories) {
    const Trajectory& p = t.path;
    const std::string vehicle = t.name.substr(t.name.find('/') + 1);
    const std::string plan = t.name.substr(0, t.name.find('/'));
    const bool reached = p.status == TrajectoryStatus::reached;
    OGRFeature* f = lines.feature();
    f->SetField("name", t.name.c_str());
    f->SetField("vehicle", vehicle.c_str());
    f->SetField("plan", plan.c_str());
    f->SetField("role", role_name(t.role));
    f->SetField("status", to_string(p.status));
    f->SetField("speed_mps", t.speed_mps);
    set_time(f, "departure", p.departure);
    f->SetField("departure_iso", format_iso8601(p.departure).c_str());
    if (reached) {
      set_time(f, "arrival", p.arrival);
      f->SetField("arrival_iso", format_iso8601(p.arrival).c_str());
      f->SetField("duration_s", p.travel_time_s());
      f->SetField("length_m", p.path_length_m);
    }
    set_number(f, "mismatch_s", t.mismatch_s);
    if (p.points.size() >= 2) {
      OGRLineString line;
      for (const auto& q : p.points) line.addPoint(q.x_m, q.y_m);
      f->SetGeometry(&line);
    }
    lines.add(f);
    for (std::size_t k = 0; k < p.points.size(); ++k) {
      const TrajectoryPoint& q = p.points[k];
      OGRFeature* g = points.feature();
      g->SetField("trajectory", t.name.c_str());
      g->SetField("seq", static_cast<int>(k));
      set_time(g, "time", q.time);
      g->SetField("time_iso", format_iso8601(q.time).c_str());
      g->SetField("heading_deg", q.heading_deg);
      g->SetField("speed_over_ground_mps", q.speed_over_ground_mps);
      g->SetField("path_length_m", q.path_length_m);
      set_number(g, "speed_through_water_mps", q.speed_through_water_mps);
      set_number(g, "energy_used_wh", q.energy_used_j / 3600);
      set_number(g, "depth_m", q.depth_m);
      OGRPoint pt(q.x_m, q.y_m);
      g->SetGeometry(&pt);
      points.add(g);
    }
  }
}

void write_isochrones(GDALDataset& ds, OGRSpatialReference& srs, const VectorProducts& v) {
  OgrLayer layer(ds, "isochrones", wkbMultiLineString, srs,
              {{"departure", OFTDateTime}, {"departure_iso", OFTString}, {"level_s", OFTReal}, {"level_h", OFTReal},
               {"level_label", OFTString}});
  if (!v.isochrones) return;
  const Isochrones& iso = *v.isochrones;
  for (std::size_t k = 0; k < iso.departures.size(); ++k) {
    const std::vector<float> layer_values(iso.value_s.begin() + k * iso.grid.size(),
                                          iso.value_s.begin() + (k + 1) * iso.grid.size());
    std::vector<double> levels;
    for (double l : iso.levels_s)
      if (l > 0) levels.push_back(l);  // 0 is the target disc itself
    for (ContourFeature& c : contour_features(iso.grid, layer_values, levels, false)) {
      OGRFeature* f = layer.feature();
      set_time(f, "departure", iso.departures[k]);
      f->SetField("departure_iso", format_iso8601(iso.departures[k]).c_str());
      f->SetField("level_s", c.level_min);
      f->SetField("level_h", c.level_min / 3600.0);
      f->SetField("level_label", duration_label(c.level_min).c_str());
      f->SetGeometryDirectly(OGRGeometryFactory::forceToMultiLineString(c.geometry.release()));
      layer.add(f);
    }
  }
}

void write_rendezvous(GDALDataset& ds, OGRSpatialReference& srs, const VectorProducts& v) {
  const std::vector<std::pair<std::string, OGRFieldType>> fields = {
      {"plan", OFTString},           {"follower", OFTString},           {"leader_departure", OFTDateTime},
      {"leader_arrival", OFTDateTime}, {"leader_departure_iso", OFTString}, {"leader_arrival_iso", OFTString},
      {"band_s", OFTReal},           {"mismatch_min_s", OFTReal},       {"mismatch_max_s", OFTReal}};
  OgrLayer sets(ds, "rendezvous_level_sets", wkbMultiLineString, srs, fields);
  OgrLayer bands(ds, "rendezvous_bands", wkbMultiPolygon, srs, fields);
  for (const RendezvousPair* r : v.rendezvous) {
    if (!r->leader_reachable) continue;
    const RendezvousMaps& m = r->maps;
    auto fill = [&](OGRFeature* f, const ContourFeature& c) {
      f->SetField("plan", r->plan.c_str());
      f->SetField("follower", r->follower.c_str());
      set_time(f, "leader_departure", m.leader_departure);
      set_time(f, "leader_arrival", m.leader_arrival);
      f->SetField("leader_departure_iso", format_iso8601(m.leader_departure).c_str());
      f->SetField("leader_arrival_iso", format_iso8601(m.leader_arrival).c_str());
      f->SetField("band_s", m.band_s);
      f->SetField("mismatch_min_s", c.level_min);
      f->SetField("mismatch_max_s", c.level_max);
    };
    for (ContourFeature& c : contour_features(v.grid, m.same_departure_mismatch_s, {0.0}, false)) {
      OGRFeature* f = sets.feature();
      fill(f, c);
      f->SetGeometryDirectly(OGRGeometryFactory::forceToMultiLineString(c.geometry.release()));
      sets.add(f);
    }
    // The polygons between the levels -eps and +eps are the band.
    for (ContourFeature& c : contour_features(v.grid, m.same_departure_mismatch_s, {-m.band_s, m.band_s}, true)) {
      if (!(std::fabs(c.level_min + m.band_s) < 1e-6 && std::fabs(c.level_max - m.band_s) < 1e-6)) continue;
      OGRFeature* f = bands.feature();
      fill(f, c);
      f->SetGeometryDirectly(OGRGeometryFactory::forceToMultiPolygon(c.geometry.release()));
      bands.add(f);
    }
  }
}

void write_points(GDALDataset& ds, OGRSpatialReference& srs, const VectorProducts& v) {
  OgrLayer target(ds, "target", wkbPoint, srs, {{"name", OFTString}, {"radius_m", OFTReal}});
  OGRFeature* f = target.feature();
  f->SetField("name", "target");
  f->SetField("radius_m", v.target.radius_m);
  OGRPoint c(v.target.x_m, v.target.y_m);
  f->SetGeometry(&c);
  target.add(f);
  OgrLayer deps(ds, "departure_points", wkbPoint, srs,
             {{"name", OFTString}, {"kind", OFTString}, {"vehicle", OFTString}, {"time", OFTDateTime},
              {"time_iso", OFTString}});
  for (const DeparturePoint& d : v.departures) {
    OGRFeature* g = deps.feature();
    g->SetField("name", d.name.c_str());
    g->SetField("kind", d.kind.c_str());
    g->SetField("vehicle", d.vehicle.c_str());
    set_time(g, "time", d.time);
    g->SetField("time_iso", format_iso8601(d.time).c_str());
    OGRPoint p(d.x_m, d.y_m);
    g->SetGeometry(&p);
    deps.add(g);
  }
}

void write_land(GDALDataset& ds, OGRSpatialReference& srs, const VectorProducts& v) {
  if (v.land.empty()) return;
  OgrLayer land(ds, "land", wkbMultiPolygon, srs, {{"kind", OFTString}});
  for (auto& g : mask_polygons(v.grid, v.land)) {
    OGRFeature* f = land.feature();
    f->SetField("kind", "obstacle at the window start");
    f->SetGeometryDirectly(OGRGeometryFactory::forceToMultiPolygon(g.release()));
    land.add(f);
  }
}

}  // namespace

void write_geopackage(const std::filesystem::path& path, const VectorProducts& v) {
  register_gdal_drivers();
  GDALDriver* gpkg = GetGDALDriverManager()->GetDriverByName("GPKG");
  if (!gpkg) throw std::runtime_error("GDAL has no GPKG driver");
  OGRSpatialReference srs;
  if (srs.importFromWkt(v.crs_wkt.c_str()) != OGRERR_NONE)
    throw std::runtime_error(path.string() + ": the maps' CRS is not WKT GDAL can read");
  srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  AtomicOutput file(path);
  {
    std::unique_ptr<GDALDataset, GdalCloser> ds(gpkg->Create(file.temporary().c_str(), 0, 0, 0, GDT_Unknown, nullptr));
    if (!ds) throw std::runtime_error(path.string() + ": GDAL GPKG: " + CPLGetLastErrorMsg());
    for (const auto& [k, val] : v.provenance) ds->SetMetadataItem(k.c_str(), val.c_str());
    ds->StartTransaction();
    write_trajectories(*ds, srs, v);
    write_isochrones(*ds, srs, v);
    write_rendezvous(*ds, srs, v);
    write_points(*ds, srs, v);
    write_land(*ds, srs, v);
    if (v.mission) write_mission_stops(*ds, srs, *v.mission);
    write_layer_styles(*ds, vector_layer_styles(v));
    if (ds->CommitTransaction() != OGRERR_NONE) throw std::runtime_error(path.string() + ": GeoPackage commit failed");
  }
  file.commit();
}

}  // namespace tideplan
