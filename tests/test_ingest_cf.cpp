// CF-generic files through ingest and regrid: 2-D lon/lat found through `coordinates`,
// east/north or grid-relative currents, packing, fill values, valid_range and missing_value
// as missing data, a depth axis, 1-D lon/lat, projected x/y with a grid_mapping, and
// forecast.nc itself read back as CF.
#include <catch2/catch.hpp>

#include <netcdf.h>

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

PlaneVector linear_current(double t, double x, double y) {
  return {0.3 + 2e-4 * (x - 520000) + 1e-5 * t / 60, 0.4 - 1.5e-4 * (y - 4260000)};
}

Scenario cf_scenario(const std::filesystem::path& dir, const std::string& model, const ModelFixture& f,
                     const std::string& layout = "cf", const std::string& forecast_lines = "") {
  ScenarioText st = scenario_around_middle(f, model, layout, (dir / "out").string());
  st.forecast_extra = forecast_lines;
  write_text(dir / "s.yaml", st.yaml());
  return load_scenario(dir / "s.yaml");
}

// Nodes whose quadrilateral of model centres touches land (rows 9-11, cols 12-14) are left
// out: there the mean over the wet corners is not exact for a linear current.
double flow_error(const FlowField& flow, const ModelGridSpec& spec, std::size_t& checked) {
  double worst = 0;
  checked = 0;
  for (std::size_t k = 0; k < flow.times.size(); ++k)
    for (int j = 0; j < flow.grid.ny; ++j)
      for (int i = 0; i < flow.grid.nx; ++i) {
        const std::size_t p = flow.at(k, i, j);
        double r, c;
        model_coordinates(spec, flow.grid.x(i), flow.grid.y(j), r, c);
        if (flow.obstacle[p] || (r > 8 && r < 12 && c > 11 && c < 15)) continue;
        const PlaneVector want = linear_current(flow.times[k] - kFixtureEpoch, flow.grid.x(i), flow.grid.y(j));
        worst = std::max({worst, std::fabs(flow.u_mps[p] - want.x), std::fabs(flow.v_mps[p] - want.y)});
        ++checked;
      }
  return worst;
}

}  // namespace

TEST_CASE("CF: packed east/north currents on a rotated curvilinear grid with land as fill values") {
  const auto dir = temp_dir("cf-packed");
  ModelFixture f;
  f.grid.rotation_deg = 30;
  f.times_s = every_10min(3);
  f.current = linear_current;
  f.pack_currents = true;
  f.land = [](int r, int c) { return r >= 9 && r < 12 && c >= 12 && c < 15; };
  write_cf((dir / "cf.nc").string(), f);
  const Scenario s = cf_scenario(dir, (dir / "cf.nc").string(), f);
  const ForecastArtefact a = ingest_forecast(s);
  REQUIRE(centre_current_error(f, a.forecast) < 1e-4);  // packing quantises to 1e-4
  REQUIRE_FALSE(a.forecast.grid.in_domain[a.forecast.grid.index(10, 13)]);
  REQUIRE(a.forecast.grid.bed_depth_m[a.forecast.grid.index(5, 5)] == 10);
  const FlowField flow = regrid_forecast(s, a.forecast);
  std::size_t checked;
  const double worst = flow_error(flow, f.grid, checked);
  INFO("worst " << worst);
  REQUIRE(checked > 500);
  REQUIRE(worst < 1e-3);
}

TEST_CASE("CF: grid-relative x/y currents with a grid angle in degrees") {
  const auto dir = temp_dir("cf-relative");
  ModelFixture f;
  f.grid.rotation_deg = 30;
  f.times_s = every_10min(3);
  f.current = linear_current;
  write_cf((dir / "cf.nc").string(), f, {true, {}});
  const Scenario s = cf_scenario(dir, (dir / "cf.nc").string(), f, "cf", "  variables:\n    angle: grid_angle\n");
  const ForecastArtefact a = ingest_forecast(s);
  REQUIRE(centre_current_error(f, a.forecast) < 1e-5);
}

TEST_CASE("CF: valid_range and missing_value mark missing data like _FillValue") {
  const auto dir = temp_dir("cf-valid");
  ModelFixture f;
  f.times_s = every_10min(3);
  f.current = linear_current;
  write_cf((dir / "cf.nc").string(), f);
  int id, u, v;
  REQUIRE(nc_open((dir / "cf.nc").c_str(), NC_WRITE, &id) == NC_NOERR);
  REQUIRE(nc_inq_varid(id, "uo", &u) == NC_NOERR);
  REQUIRE(nc_inq_varid(id, "vo", &v) == NC_NOERR);
  REQUIRE(nc_redef(id) == NC_NOERR);
  const float range[2] = {-20, 20}, missing = -99;
  REQUIRE(nc_put_att_float(id, u, "valid_range", NC_FLOAT, 2, range) == NC_NOERR);
  REQUIRE(nc_put_att_float(id, v, "missing_value", NC_FLOAT, 1, &missing) == NC_NOERR);
  REQUIRE(nc_enddef(id) == NC_NOERR);
  const float big = 500;
  for (std::size_t t = 0; t < f.times_s.size(); ++t) {
    const std::size_t a[3] = {t, 3, 4}, b[3] = {t, 6, 7};
    REQUIRE(nc_put_var1_float(id, u, a, &big) == NC_NOERR);
    REQUIRE(nc_put_var1_float(id, v, b, &missing) == NC_NOERR);
  }
  REQUIRE(nc_close(id) == NC_NOERR);
  const ForecastArtefact art = ingest_forecast(cf_scenario(dir, (dir / "cf.nc").string(), f));
  const ModelForecast& m = art.forecast;
  REQUIRE_FALSE(m.grid.in_domain[m.grid.index(3, 4)]);
  REQUIRE_FALSE(m.grid.in_domain[m.grid.index(6, 7)]);
  REQUIRE_FALSE(m.state.wet[m.grid.index(3, 4)]);
  REQUIRE(m.state.wet[m.grid.index(3, 5)]);
  REQUIRE(centre_current_error(f, m) < 1e-5);
}

TEST_CASE("CF: a depth axis and forecast.current_layer") {
  ModelFixture f;
  f.times_s = every_10min(3);
  f.current = linear_current;
  const CfOptions levels{false, {0, 5, 10}};  // factors 1, 2/3, 1/2
  const auto d1 = temp_dir("cf-surface");
  write_cf((d1 / "cf.nc").string(), f, levels);
  REQUIRE(centre_current_error(f, ingest_forecast(cf_scenario(d1, (d1 / "cf.nc").string(), f)).forecast) < 1e-5);
  const auto d2 = temp_dir("cf-depth");
  write_cf((d2 / "cf.nc").string(), f, levels);
  const auto s2 = cf_scenario(d2, (d2 / "cf.nc").string(), f, "cf", "  current_layer: 2.5m\n");
  REQUIRE(centre_current_error(f, ingest_forecast(s2).forecast, 0.5 * (1 + 2.0 / 3)) < 1e-5);
  const auto d3 = temp_dir("cf-average");
  write_cf((d3 / "cf.nc").string(), f, levels);
  const auto s3 = cf_scenario(d3, (d3 / "cf.nc").string(), f, "cf", "  current_layer: depth_average\n");
  // Levels stand for 0-2.5, 2.5-7.5 and 7.5-10 m.
  REQUIRE(centre_current_error(f, ingest_forecast(s3).forecast, (2.5 * 1 + 5 * 2.0 / 3 + 2.5 * 0.5) / 10) < 1e-5);
}

TEST_CASE("CF: 1-D longitude and latitude coordinate variables") {
  const auto dir = temp_dir("cf-1d");
  const std::size_t nx = 40, ny = 30, nt = 19;
  std::vector<double> lon(nx), lat(ny), t(nt);
  for (std::size_t i = 0; i < nx; ++i) lon[i] = -8.80 + 0.001 * i;
  for (std::size_t j = 0; j < ny; ++j) lat[j] = 38.48 + 0.001 * j;
  for (std::size_t k = 0; k < nt; ++k) t[k] = k * 10.0;  // minutes
  std::vector<float> u(nt * ny * nx, 0.3f), v(nt * ny * nx, -0.2f);
  {
    NcFile nc = NcFile::create(dir / "cf.nc");
    nc.define_dim("time", nt);
    nc.define_dim("lat", ny);
    nc.define_dim("lon", nx);
    nc.define_var("time", NC_DOUBLE, {"time"});
    nc.put_att("time", "units", "minutes since 2018-09-10");
    nc.define_var("lat", NC_DOUBLE, {"lat"});
    nc.put_att("lat", "units", "degrees_north");
    nc.define_var("lon", NC_DOUBLE, {"lon"});
    nc.put_att("lon", "units", "degrees_east");
    nc.define_var("east", NC_FLOAT, {"time", "lat", "lon"});
    nc.define_var("north", NC_FLOAT, {"time", "lat", "lon"});
    nc.end_definitions();
    nc.write("time", t.data());
    nc.write("lat", lat.data());
    nc.write("lon", lon.data());
    nc.write("east", u.data());
    nc.write("north", v.data());
    nc.close();
  }
  ScenarioText st;
  st.forecast = (dir / "cf.nc").string();
  st.layout = "cf";
  st.work_dir = (dir / "out").string();
  st.lon_min = -8.79, st.lon_max = -8.77, st.lat_min = 38.485, st.lat_max = 38.50;
  st.target_lon = -8.78, st.target_lat = 38.49;
  st.forecast_extra = "  variables:\n    u: east\n    v: north\n";
  write_text(dir / "s.yaml", st.yaml());
  const Scenario s = load_scenario(dir / "s.yaml");
  const ForecastArtefact a = ingest_forecast(s);
  REQUIRE(a.forecast.grid.lon_deg[a.forecast.grid.index(2, 3)] == Approx(-8.797));
  REQUIRE(a.forecast.grid.lat_deg[a.forecast.grid.index(2, 3)] == Approx(38.482));
  const FlowField flow = regrid_forecast(s, a.forecast);
  const Projection p("EPSG:32629");
  std::size_t water = 0;
  for (int j = 0; j < flow.grid.ny; ++j)
    for (int i = 0; i < flow.grid.nx; ++i) {
      if (flow.obstacle[flow.at(0, i, j)]) continue;
      double glon, glat;
      p.to_geo(flow.grid.x(i), flow.grid.y(j), glon, glat);
      const PlaneVector want = east_north_to_plane(p, glon, glat, {0.3, -0.2});
      REQUIRE(flow.u_mps[flow.at(0, i, j)] == Approx(want.x).margin(1e-5));
      REQUIRE(flow.v_mps[flow.at(0, i, j)] == Approx(want.y).margin(1e-5));
      ++water;
    }
  REQUIRE(water > 200);
}

TEST_CASE("forecast.nc describes itself: read back as a CF file it gives the same currents") {
  const auto dir = temp_dir("cf-artefact");
  ModelFixture f;
  f.grid.rotation_deg = 30;
  f.times_s = every_10min(3);
  f.current = linear_current;
  f.land = [](int r, int c) { return r >= 9 && r < 12 && c >= 12 && c < 15; };
  write_delft3d((dir / "map.nc").string(), f);
  const Scenario s = cf_scenario(dir, (dir / "map.nc").string(), f, "delft3d");
  const ForecastArtefact a = ingest_forecast(s);
  write_forecast(dir / "forecast.nc", a, {"test", "cf", ""});
  const ForecastArtefact back = ingest_forecast(cf_scenario(dir, (dir / "forecast.nc").string(), f, "cf"));
  const ModelForecast &x = a.forecast, &y = back.forecast;
  REQUIRE(y.times == x.times);
  REQUIRE(y.state.wet == x.state.wet);
  REQUIRE(y.state.east_mps == x.state.east_mps);
  REQUIRE(y.state.north_mps == x.state.north_mps);
  REQUIRE(y.state.water_level_m == x.state.water_level_m);
  const ForecastArtefact direct = read_forecast(dir / "forecast.nc");
  REQUIRE(direct.forecast.state.east_mps == x.state.east_mps);
  REQUIRE(direct.forecast.grid.in_domain == x.grid.in_domain);
}

TEST_CASE("CF on a projected grid: projection_x/y_coordinate in the grid_mapping's CRS, or in forecast.crs") {
  ModelFixture f;
  f.times_s = every_10min(3);
  f.current = linear_current;
  const ModelGeometry g = model_geometry(f.grid);
  const Projection utm(f.grid.crs);
  CfOptions o;
  o.projected = true;
  o.crs_wkt = utm.wkt();
  const auto d1 = temp_dir("cf-projected");
  write_cf((d1 / "cf.nc").string(), f, o);
  const Scenario s = cf_scenario(d1, (d1 / "cf.nc").string(), f);
  const ModelForecast m = ingest_forecast(s).forecast;
  for (std::size_t q = 0; q < g.lon.size(); q += 37) {
    REQUIRE(m.grid.lon_deg[q] == Approx(g.lon[q]).margin(1e-9));
    REQUIRE(m.grid.lat_deg[q] == Approx(g.lat[q]).margin(1e-9));
  }
  REQUIRE(centre_current_error(f, m) < 1e-5);
  std::size_t checked;
  REQUIRE(flow_error(regrid_forecast(s, m), f.grid, checked) < 1e-3);
  REQUIRE(checked > 500);

  // A grid_mapping without its WKT: refused, naming forecast.crs; which then supplies it.
  o.crs_wkt.clear();
  const auto d2 = temp_dir("cf-projected-no-crs");
  write_cf((d2 / "cf.nc").string(), f, o);
  REQUIRE_THROWS_WITH(ingest_forecast(cf_scenario(d2, (d2 / "cf.nc").string(), f)),
                      Catch::Contains("'uo' lies on projected x/y") && Catch::Contains("forecast.crs"));
  const ModelForecast m2 = ingest_forecast(cf_scenario(d2, (d2 / "cf.nc").string(), f, "cf", "  crs: EPSG:32629\n")).forecast;
  REQUIRE(m2.grid.lon_deg[77] == Approx(g.lon[77]).margin(1e-9));
  REQUIRE(centre_current_error(f, m2) < 1e-5);
}
