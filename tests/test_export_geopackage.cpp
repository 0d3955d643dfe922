// tideplan.gpkg and the waypoint files read back with OGR: every layer, its CRS, fields and
// geometries against maps.nc, and the CSV/KML waypoints against the trajectories.
#include <catch2/catch.hpp>

#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include <cmath>
#include <memory>
#include <set>
#include <sstream>

#include "io/artefacts/maps_artefact.hpp"
#include "io/geo/projection.hpp"
#include "tests/support/exported_scenario.hpp"
#include "tests/support/gdal_datasets.hpp"

namespace fs = std::filesystem;
using namespace tideplan;
using namespace tideplan::test;

namespace {

OGRLayer& layer(GDALDataset& d, const char* name) {
  OGRLayer* l = d.GetLayerByName(name);
  INFO(name);
  REQUIRE(l);
  OGRSpatialReference utm;
  utm.importFromEPSG(32629);
  REQUIRE(l->GetSpatialRef());
  CHECK(l->GetSpatialRef()->IsSame(&utm));
  return *l;
}

const NamedTrajectory& trajectory(const MapsArtefact& m, const std::string& name) {
  for (const auto& t : m.trajectories)
    if (t.name == name) return t;
  FAIL("no trajectory " << name);
  throw std::logic_error("unreachable");
}

}  // namespace

TEST_CASE("tideplan.gpkg: trajectories and their time-stamped points match maps.nc") {
  const TinyScenario& s = exported_tiny_scenario();
  const MapsArtefact m = read_maps(s.work / "maps.nc");
  Dataset d = open_vectors(s.work / "tideplan.gpkg");
  CHECK(std::string(d->GetMetadataItem("TIDEPLAN_SCENARIO")) == "tiny");
  OGRLayer& lines = layer(*d, "trajectories");
  // The best deployment's own path (planned by derive), the rendezvous leader and both followers.
  REQUIRE(m.best);
  REQUIRE(m.trajectories.front().name == "deployment/" + m.vehicle_name);
  CHECK(lines.GetFeatureCount() == int(m.trajectories.size()));
  int checked = 0;
  for (auto& f : lines) {
    const std::string name = f->GetFieldAsString("name");
    if (name.rfind("deployment/", 0) == 0) {
      CHECK(std::string(f->GetFieldAsString("status")) == "reached");
      continue;
    }
    const NamedTrajectory& t = trajectory(m, name);
    INFO(name);
    REQUIRE(t.path.status == TrajectoryStatus::reached);
    CHECK(std::string(f->GetFieldAsString("departure_iso")) == format_iso8601(t.path.departure));
    CHECK(std::string(f->GetFieldAsString("arrival_iso")) == format_iso8601(t.path.arrival));
    CHECK(f->GetFieldAsDouble("duration_s") == Approx(t.path.travel_time_s()));
    CHECK(f->GetFieldAsDouble("length_m") == Approx(t.path.path_length_m));
    CHECK(std::string(f->GetFieldAsString("vehicle")) == name.substr(name.find('/') + 1));
    int y, mo, day, h, mi, tz;
    float sec;
    REQUIRE(f->GetFieldAsDateTime(f->GetFieldIndex("departure"), &y, &mo, &day, &h, &mi, &sec, &tz));
    CHECK(tz == 100);  // UTC
    const OGRLineString* g = f->GetGeometryRef()->toLineString();
    REQUIRE(g->getNumPoints() == int(t.path.points.size()));
    CHECK(g->getX(0) == Approx(t.path.points.front().x_m));
    CHECK(g->getY(g->getNumPoints() - 1) == Approx(t.path.points.back().y_m));
    // The path ends on the edge of the target disc.
    CHECK(std::hypot(g->getX(g->getNumPoints() - 1) - s.target_x_m, g->getY(g->getNumPoints() - 1) - s.target_y_m) ==
          Approx(s.target_radius_m).margin(5));
    ++checked;
  }
  CHECK(checked == int(m.trajectories.size()) - 1);
  OGRLayer& points = layer(*d, "trajectory_points");
  std::size_t n = 0;
  for (const auto& t : m.trajectories) n += t.path.points.size();
  CHECK(points.GetFeatureCount() == GIntBig(n));
  points.SetAttributeFilter("trajectory = 'meet/leader' AND seq = 0");
  auto first = std::unique_ptr<OGRFeature>(points.GetNextFeature());
  REQUIRE(first);
  CHECK(std::string(first->GetFieldAsString("time_iso")) == "2018-09-13T00:20Z");
  CHECK(first->GetGeometryRef()->toPoint()->getX() == Approx(481500));
}

TEST_CASE("tideplan.gpkg: isochrones are GDAL contours of V at the levels of maps.nc") {
  const TinyScenario& s = exported_tiny_scenario();
  const MapsArtefact m = read_maps(s.work / "maps.nc");
  Dataset d = open_vectors(s.work / "tideplan.gpkg");
  OGRLayer& iso = layer(*d, "isochrones");
  REQUIRE(iso.GetFeatureCount() > 3);
  const Isochrones& I = m.isochrones;
  int checked = 0, close = 0;
  for (auto& f : iso) {
    const double level = f->GetFieldAsDouble("level_s");
    CHECK(std::fmod(level, 600.0) == Approx(0).margin(1e-6));  // isochrone_step 10min
    CHECK(std::string(f->GetFieldAsString("departure_iso")) == "2018-09-13T00:00Z");
    // Each vertex lies where V interpolates to the level (bilinear between grid nodes).
    const OGRMultiLineString* ml = f->GetGeometryRef()->toMultiLineString();
    for (const OGRLineString* line : *ml)
      for (int k = 0; k < line->getNumPoints(); k += 7) {
        const double fi = I.grid.fi(line->getX(k)), fj = I.grid.fj(line->getY(k));
        const int i = std::min(int(fi), I.grid.nx - 2), j = std::min(int(fj), I.grid.ny - 2);
        const double a = fi - i, b = fj - j;
        auto v = [&](int di, int dj) { return double(I.value_s[I.grid.index(i + di, j + dj)]); };
        const double here = (1 - a) * (1 - b) * v(0, 0) + a * (1 - b) * v(1, 0) + (1 - a) * b * v(0, 1) + a * b * v(1, 1);
        if (std::isnan(here)) continue;
        // Vertices lie on cell edges, where V is linear: close. Saddle squares get GDAL's
        // centre vertex, where bilinear and GDAL's interpolation differ by up to a cell's change.
        CHECK(here == Approx(level).margin(100));
        close += std::fabs(here - level) < 10;
        ++checked;
      }
  }
  CHECK(checked > 10);
  CHECK(close >= 0.8 * checked);
}

TEST_CASE("tideplan.gpkg: rendezvous level sets and bands, target, departures and land") {
  const TinyScenario& s = exported_tiny_scenario();
  const MapsArtefact m = read_maps(s.work / "maps.nc");
  Dataset d = open_vectors(s.work / "tideplan.gpkg");
  OGRLayer& sets = layer(*d, "rendezvous_level_sets");
  CHECK(sets.GetFeatureCount() >= 2);  // one zero contour per pair
  OGRLayer& bands = layer(*d, "rendezvous_bands");
  REQUIRE(bands.GetFeatureCount() >= 2);
  for (auto& f : bands) {
    CHECK(f->GetFieldAsDouble("mismatch_min_s") == Approx(-300));
    CHECK(f->GetFieldAsDouble("mismatch_max_s") == Approx(300));
    // The band polygons cover the cells of maps.nc's band (up to the half-cell outline).
    const std::string follower = f->GetFieldAsString("follower");
    const RendezvousPair& r = follower == "auv-2" ? m.rendezvous[0] : m.rendezvous[1];
    const double area = f->GetGeometryRef()->toMultiPolygon()->get_Area();
    std::size_t cells = 0;
    for (auto b : r.maps.band) cells += b;
    CHECK(area == Approx(cells * 100.0 * 100.0).epsilon(0.35));
  }
  OGRLayer& target = layer(*d, "target");
  REQUIRE(target.GetFeatureCount() == 1);
  auto t = std::unique_ptr<OGRFeature>(target.GetNextFeature());
  CHECK(t->GetGeometryRef()->toPoint()->getX() == Approx(s.target_x_m));
  CHECK(t->GetFieldAsDouble("radius_m") == Approx(s.target_radius_m));
  OGRLayer& deps = layer(*d, "departure_points");
  CHECK(deps.GetFeatureCount() == int(m.trajectories.size()));  // the best deployment's is "best deployment"
  OGRLayer& land = layer(*d, "land");
  REQUIRE(land.GetFeatureCount() == 1);
  auto l = std::unique_ptr<OGRFeature>(land.GetNextFeature());
  // The land block: 10 columns x 8 rows of 100 m cells.
  CHECK(l->GetGeometryRef()->toMultiPolygon()->get_Area() == Approx(10 * 8 * 1e4));
}

TEST_CASE("waypoint CSV and KML per trajectory, in WGS 84 with UTC times") {
  const TinyScenario& s = exported_tiny_scenario();
  const MapsArtefact m = read_maps(s.work / "maps.nc");
  const NamedTrajectory& t = trajectory(m, "meet/auv-2");
  std::istringstream csv(read_text(s.work / "waypoints" / "meet_auv-2.csv"));
  std::string line;
  std::getline(csv, line);
  CHECK(line == "lat,lon,time,speed,heading_deg,speed_over_ground_mps");
  std::getline(csv, line);
  double lat, lon;
  char time[32];
  REQUIRE(std::sscanf(line.c_str(), "%lf,%lf,%31[^,]", &lat, &lon, time) == 3);
  const Projection utm("EPSG:32629");
  double x, y;
  utm.to_plane(lon, lat, x, y);
  CHECK(x == Approx(t.path.points[0].x_m).margin(0.05));
  CHECK(y == Approx(t.path.points[0].y_m).margin(0.05));
  CHECK(std::string(time) == format_iso8601(t.path.departure));
  std::size_t rows = 1;
  while (std::getline(csv, line)) {
    ++rows;
    CHECK(line.find(",-0.0,") == std::string::npos);  // headings 0-360, no negative zero
  }
  CHECK(rows == t.path.points.size());

  Dataset kml = open_vectors(s.work / "waypoints" / "meet_auv-2.kml");
  OGRLayer* pts = kml->GetLayerByName("waypoints");
  REQUIRE(pts);
  CHECK(pts->GetFeatureCount() == GIntBig(t.path.points.size()));
  // Each waypoint's <when> is the time its name says (both to the nearest second).
  for (auto& w : *pts) {
    int y, mo, day, h, mi, tz;
    float sec;
    REQUIRE(w->GetFieldAsDateTime(w->GetFieldIndex("timestamp"), &y, &mo, &day, &h, &mi, &sec, &tz));
    char when[32];
    std::snprintf(when, sizeof when, "%04d-%02d-%02dT%02d:%02d:%02dZ", y, mo, day, h, mi, int(sec));
    const std::string name = w->GetFieldAsString("name");
    INFO(name);
    CHECK(parse_iso8601(when) == parse_iso8601(name));
  }
  OGRLayer* path = kml->GetLayerByName("path");
  REQUIRE(path);
  auto f = std::unique_ptr<OGRFeature>(path->GetNextFeature());
  REQUIRE(f);
  CHECK(f->GetGeometryRef()->toLineString()->getX(0) == Approx(lon).margin(1e-6));
}

TEST_CASE("tideplan.gpkg: every time a UTC DateTime, every vector layer a default QGIS style") {
  const TinyScenario& s = exported_tiny_scenario();
  const MapsArtefact m = read_maps(s.work / "maps.nc");
  Dataset d = open_vectors(s.work / "tideplan.gpkg");
  // Every field named like a time is a DateTime stored in UTC (TZFlag 100).
  int times = 0;
  for (const char* name : {"trajectories", "trajectory_points", "isochrones", "rendezvous_level_sets",
                           "rendezvous_bands", "departure_points"}) {
    OGRLayer& l = layer(*d, name);
    OGRFeatureDefn* defn = l.GetLayerDefn();
    l.ResetReading();
    auto f = std::unique_ptr<OGRFeature>(l.GetNextFeature());
    REQUIRE(f);
    for (int k = 0; k < defn->GetFieldCount(); ++k) {
      const std::string field = defn->GetFieldDefn(k)->GetNameRef();
      const bool timeish = field == "time" || field == "departure" || field == "arrival" ||
                           field == "leader_departure" || field == "leader_arrival";
      if (!timeish) continue;
      INFO(name << "." << field);
      CHECK(defn->GetFieldDefn(k)->GetType() == OFTDateTime);
      int y, mo, day, h, mi, tz;
      float sec;
      REQUIRE(f->GetFieldAsDateTime(k, &y, &mo, &day, &h, &mi, &sec, &tz));
      CHECK(tz == 100);
      ++times;
    }
  }
  CHECK(times == 9);
  OGRLayer& sets = layer(*d, "rendezvous_level_sets");
  sets.SetAttributeFilter("follower = 'auv-2'");
  auto r = std::unique_ptr<OGRFeature>(sets.GetNextFeature());
  REQUIRE(r);
  CHECK(std::string(r->GetFieldAsString("leader_departure_iso")) == "2018-09-13T00:20Z");
  CHECK(std::string(r->GetFieldAsString("leader_arrival_iso")) == format_iso8601(m.rendezvous[0].maps.leader_arrival));
  OGRLayer& iso = layer(*d, "isochrones");
  iso.SetAttributeFilter("level_s = 1800");
  auto i = std::unique_ptr<OGRFeature>(iso.GetNextFeature());
  REQUIRE(i);
  CHECK(std::string(i->GetFieldAsString("level_label")) == "30 min");

  OGRLayer* styles = d->GetLayerByName("layer_styles");
  REQUIRE(styles);
  std::set<std::string> styled;
  for (auto& f : *styles) {
    CHECK(std::string(f->GetFieldAsString("f_table_schema")).empty());
    CHECK(std::string(f->GetFieldAsString("f_geometry_column")) == "geom");
    CHECK(f->GetFieldAsInteger("useAsDefault") == 1);
    const std::string qml = f->GetFieldAsString("styleQML");
    CHECK(qml.find("<renderer-v2") != std::string::npos);
    styled.insert(f->GetFieldAsString("f_table_name"));
  }
  for (int k = 0; k < d->GetLayerCount(); ++k) {
    const std::string name = d->GetLayer(k)->GetName();
    INFO(name);
    if (name != "layer_styles") CHECK(styled.count(name) == 1);
  }
  CHECK(styled.size() == 8);
}
