#include "io/exports/waypoint_files.hpp"

#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <stdexcept>

#include "io/atomic_output.hpp"
#include "io/gdal_drivers.hpp"

namespace tideplan {
namespace {

// 0-360 to a tenth of a degree, never "-0.0" nor "360.0".
double heading_tenths(double deg) {
  double h = std::fmod(std::round(deg * 10.0) / 10.0, 360.0);
  if (h < 0) h += 360.0;
  if (h >= 359.95) h = 0;
  return h + 0.0;  // -0.0 + 0.0 is +0.0
}

}  // namespace

void write_waypoints_csv(const std::filesystem::path& path, const NamedTrajectory& t, const Projection& proj) {
  AtomicOutput file(path);
  {
    std::ofstream out(file.temporary());
    // A vehicle choosing its travel depth also gets the depth to hold from each point.
    bool profiled = false;
    for (const TrajectoryPoint& q : t.path.points) profiled = profiled || std::isfinite(q.depth_m);
    out << "lat,lon,time,speed,heading_deg,speed_over_ground_mps" << (profiled ? ",depth_m" : "") << "\n";
    char line[256];
    for (const TrajectoryPoint& q : t.path.points) {
      double lon, lat;
      proj.to_geo(q.x_m, q.y_m, lon, lat);
      // A vehicle choosing its speed (energy plans) follows the schedule's speed from each point.
      const double speed = std::isfinite(q.speed_through_water_mps) ? q.speed_through_water_mps : t.speed_mps;
      std::snprintf(line, sizeof line, "%.7f,%.7f,%s,%.3f,%.1f,%.3f", lat, lon, format_iso8601(q.time).c_str(), speed,
                    heading_tenths(q.heading_deg), q.speed_over_ground_mps);
      out << line;
      if (profiled) {
        std::snprintf(line, sizeof line, ",%.1f", q.depth_m);
        out << line;
      }
      out << "\n";
    }
    if (!out) throw std::runtime_error(path.string() + ": cannot write waypoints");
  }
  file.commit();
}

void write_waypoints_kml(const std::filesystem::path& path, const NamedTrajectory& t, const Projection& proj) {
  register_gdal_drivers();
  GDALDriver* kml = GetGDALDriverManager()->GetDriverByName("LIBKML");
  if (!kml) throw std::runtime_error("GDAL has no LIBKML driver");
  OGRSpatialReference wgs84;
  wgs84.SetWellKnownGeogCS("WGS84");
  wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  AtomicOutput file(path);
  {
    GDALDataset* ds = kml->Create(file.temporary().c_str(), 0, 0, 0, GDT_Unknown, nullptr);
    if (!ds) throw std::runtime_error(path.string() + ": GDAL LIBKML: " + CPLGetLastErrorMsg());
    OGRLayer* path_layer = ds->CreateLayer("path", &wgs84, wkbLineString, nullptr);
    OGRLayer* points = ds->CreateLayer("waypoints", &wgs84, wkbPoint, nullptr);
    OGRFieldDefn name("name", OFTString), desc("description", OFTString), stamp("timestamp", OFTDateTime);
    path_layer->CreateField(&name);
    path_layer->CreateField(&desc);
    points->CreateField(&name);
    points->CreateField(&desc);
    points->CreateField(&stamp);
    OGRLineString line;
    for (std::size_t k = 0; k < t.path.points.size(); ++k) {
      const TrajectoryPoint& q = t.path.points[k];
      double lon, lat;
      proj.to_geo(q.x_m, q.y_m, lon, lat);
      line.addPoint(lon, lat);
      OGRFeature f(points->GetLayerDefn());
      f.SetField("name", format_iso8601(q.time).c_str());
      char d[160];
      std::snprintf(d, sizeof d, "heading %.0f deg, %.2f m/s through the water, %.2f m/s over ground", q.heading_deg,
                    t.speed_mps, q.speed_over_ground_mps);
      f.SetField("description", d);
      // To the nearest second, as the name (format_iso8601) rounds it.
      const std::time_t whole = static_cast<std::time_t>(std::round(q.time));
      std::tm tm{};
      gmtime_r(&whole, &tm);
      f.SetField("timestamp", tm.tm_year + 1900, tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min, float(tm.tm_sec), 100);
      OGRPoint p(lon, lat);
      f.SetGeometry(&p);
      if (points->CreateFeature(&f) != OGRERR_NONE) throw std::runtime_error(path.string() + ": cannot write a waypoint");
    }
    OGRFeature f(path_layer->GetLayerDefn());
    f.SetField("name", t.name.c_str());
    f.SetField("description", (std::string("departs ") + format_iso8601(t.path.departure) +
                               (t.path.status == TrajectoryStatus::reached ? ", arrives " + format_iso8601(t.path.arrival) : ""))
                                  .c_str());
    f.SetGeometry(&line);
    if (path_layer->CreateFeature(&f) != OGRERR_NONE) throw std::runtime_error(path.string() + ": cannot write the path");
    GDALClose(ds);
  }
  file.commit();
}

}  // namespace tideplan
