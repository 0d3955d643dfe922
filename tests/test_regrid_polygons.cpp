// OGR polygons rasterised with GDAL onto the solver's grid: land polygons and exclusion zones
// become obstacles where a node's cell centre lies inside, whatever the file's CRS, and nodes
// outside area.polygon are obstacles.
#include <catch2/catch.hpp>

#include <cmath>

#include "io/stages/ingest_stage.hpp"
#include "io/stages/regrid_stage.hpp"
#include "io/scenario/scenario.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/model_fixtures.hpp"
#include "tests/support/scenario_text.hpp"

using namespace tideplan;
using namespace tideplan::test;

namespace {

std::string square_geojson(double lon0, double lat0, double lon1, double lat1) {
  char buf[600];
  std::snprintf(buf, sizeof buf,
                "{\"type\":\"FeatureCollection\",\"features\":[{\"type\":\"Feature\",\"properties\":{},"
                "\"geometry\":{\"type\":\"Polygon\",\"coordinates\":[[[%.7f,%.7f],[%.7f,%.7f],[%.7f,%.7f],[%.7f,%.7f],[%.7f,%.7f]]]}}]}",
                lon0, lat0, lon1, lat0, lon1, lat1, lon0, lat1, lon0, lat0);
  return buf;
}

// A 40 x 40-cell Delft3D model with 100 m cells, written into the folder, and the lon/lat of
// its middle cell.
struct PolygonModel {
  ModelFixture fixture;
  double lon = 0, lat = 0;
};

PolygonModel write_model(const std::filesystem::path& dir) {
  PolygonModel m;
  m.fixture.grid.rows = m.fixture.grid.cols = 40;
  m.fixture.times_s = every_10min(3);
  write_delft3d((dir / "map.nc").string(), m.fixture);
  const ModelGeometry g = model_geometry(m.fixture.grid);
  const std::size_t mid = std::size_t(20) * 40 + 20;
  m.lon = g.lon[mid], m.lat = g.lat[mid];
  return m;
}

}  // namespace

TEST_CASE("land polygons and exclusion zones (GeoJSON in lon/lat) are rasterised onto the projected grid") {
  const auto dir = temp_dir("rg-polygons");
  const PolygonModel model = write_model(dir);
  const ModelFixture& f = model.fixture;
  const double lon = model.lon, lat = model.lat;
  // Land: a lon/lat box north-west of the centre; an exclusion zone south-east of it.
  const double land[4] = {lon - 0.012, lat + 0.002, lon - 0.004, lat + 0.010};
  const double zone[4] = {lon + 0.003, lat - 0.009, lon + 0.011, lat - 0.003};
  write_text(dir / "land.geojson", square_geojson(land[0], land[1], land[2], land[3]));
  write_text(dir / "zone.geojson", square_geojson(zone[0], zone[1], zone[2], zone[3]));
  ScenarioText st;
  st.forecast = (dir / "map.nc").string();
  st.work_dir = (dir / "out").string();
  st.lon_min = lon - 0.015, st.lon_max = lon + 0.015, st.lat_min = lat - 0.012, st.lat_max = lat + 0.012;
  st.target_lon = lon, st.target_lat = lat;
  st.extra = "obstacles:\n  land_polygons: land.geojson\n  exclusion_zones: [zone.geojson]\n";
  write_text(dir / "s.yaml", st.yaml());
  const Scenario s = load_scenario(dir / "s.yaml");
  const FlowField flow = regrid_forecast(s, ingest_forecast(s).forecast);
  const Projection p("EPSG:32629");
  std::size_t in_land = 0, in_zone = 0, water = 0;
  auto inside = [](const double b[4], double x, double y, double margin) {
    return x > b[0] + margin && x < b[2] - margin && y > b[1] + margin && y < b[3] - margin;
  };
  for (int j = 0; j < flow.grid.ny; ++j)
    for (int i = 0; i < flow.grid.nx; ++i) {
      double nlon, nlat;
      p.to_geo(flow.grid.x(i), flow.grid.y(j), nlon, nlat);
      const bool obstacle = flow.obstacle[flow.at(0, i, j)];
      const double m = 2e-4;  // about 20 m: nodes that close to an edge are not judged
      if (inside(land, nlon, nlat, m)) {
        REQUIRE(obstacle);
        ++in_land;
      } else if (inside(zone, nlon, nlat, m)) {
        REQUIRE(obstacle);
        ++in_zone;
      } else if (!inside(land, nlon, nlat, -m) && !inside(zone, nlon, nlat, -m)) {
        double r, c;
        model_coordinates(f.grid, flow.grid.x(i), flow.grid.y(j), r, c);
        if (r > 0.5 && c > 0.5 && r < 38.5 && c < 38.5) {
          REQUIRE_FALSE(obstacle);
          ++water;
        }
      }
    }
  REQUIRE(in_land > 30);
  REQUIRE(in_zone > 30);
  REQUIRE(water > 200);
}

namespace {

// A triangle, the lower-left half of a box around the model's middle, as area.polygon: in
// lon/lat, or in UTM metres with the GeoJSON (2008) "crs" member.
void area_polygon_case(bool projected) {
  const auto dir = temp_dir(projected ? "rg-area-polygon-utm" : "rg-area-polygon");
  const PolygonModel model = write_model(dir);
  const double lon = model.lon, lat = model.lat;
  double corner[4][2] = {{lon - 0.01, lat - 0.008}, {lon + 0.01, lat - 0.008}, {lon - 0.01, lat + 0.008},
                         {lon - 0.01, lat - 0.008}};
  const Projection utm("EPSG:32629");
  if (projected)
    for (auto& c : corner) utm.to_plane(c[0], c[1], c[0], c[1]);
  char buf[800];
  std::snprintf(buf, sizeof buf,
                "{\"type\":\"FeatureCollection\",%s\"features\":[{\"type\":\"Feature\",\"properties\":{},"
                "\"geometry\":{\"type\":\"Polygon\",\"coordinates\":[[[%.7f,%.7f],[%.7f,%.7f],[%.7f,%.7f],[%.7f,%.7f]]]}}]}",
                projected ? "\"crs\":{\"type\":\"name\",\"properties\":{\"name\":\"urn:ogc:def:crs:EPSG::32629\"}}," : "",
                corner[0][0], corner[0][1], corner[1][0], corner[1][1], corner[2][0], corner[2][1], corner[3][0],
                corner[3][1]);
  write_text(dir / "area.geojson", buf);
  ScenarioText st;
  st.forecast = (dir / "map.nc").string();
  st.work_dir = (dir / "out").string();
  st.target_lon = lon - 0.005, st.target_lat = lat - 0.004;
  std::string yaml = st.yaml();
  yaml.insert(yaml.find("area:\n") + 6, "  polygon: area.geojson\n");
  // No box: all four limits zero.
  for (const char* k : {"lon_min", "lon_max", "lat_min", "lat_max"}) {
    const auto at = yaml.find(std::string("  ") + k + ": ");
    yaml.replace(at, yaml.find('\n', at) - at, std::string("  ") + k + ": 0");
  }
  write_text(dir / "s.yaml", yaml);
  const Scenario s = load_scenario(dir / "s.yaml");
  const FlowField flow = regrid_forecast(s, ingest_forecast(s).forecast);
  const Projection p("EPSG:32629");
  double x0, y0, x1, y1;
  p.to_plane(lon - 0.01, lat - 0.008, x0, y0);
  p.to_plane(lon + 0.01, lat + 0.008, x1, y1);
  REQUIRE(flow.grid.x0_m < x0 + 100);
  REQUIRE(flow.grid.x_max_m() > x1 - 100);
  std::size_t in = 0, out = 0;
  for (int j = 0; j < flow.grid.ny; ++j)
    for (int i = 0; i < flow.grid.nx; ++i) {
      double nlon, nlat;
      p.to_geo(flow.grid.x(i), flow.grid.y(j), nlon, nlat);
      // Inside the triangle when below the line from (lon + 0.01, lat - 0.008) to (lon - 0.01, lat + 0.008).
      const double d = (nlon - lon) / 0.01 + (nlat - lat) / 0.008;  // < 0 inside
      if (std::fabs(d) < 0.05 || nlon < lon - 0.0098 || nlat < lat - 0.0078) continue;
      REQUIRE(bool(flow.obstacle[flow.at(0, i, j)]) == (d > 0));
      (d > 0 ? out : in) += 1;
    }
  REQUIRE(in > 50);
  REQUIRE(out > 50);
}

}  // namespace

TEST_CASE("nodes outside area.polygon are obstacles, and the grid covers the polygon's extent") {
  area_polygon_case(false);
}

TEST_CASE("area.polygon in a projected CRS covers the same nodes as in lon/lat") {
  area_polygon_case(true);
}
