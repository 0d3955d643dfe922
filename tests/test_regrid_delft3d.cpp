// Delft3D fixtures through ingest and regrid to the solver's grid: an analytic current
// recovered along the projected axes, land that neither takes nor gives velocity, drying
// cells as time-varying obstacles, and the area outside the model.
#include <catch2/catch.hpp>

#include <cmath>

#include "io/stages/ingest_stage.hpp"
#include "io/stages/regrid_stage.hpp"
#include "io/geo/projection.hpp"
#include "io/scenario/scenario.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/model_fixtures.hpp"
#include "tests/support/scenario_text.hpp"

using namespace tideplan;
using namespace tideplan::test;

namespace {

const UtcSeconds kEpoch = kFixtureEpoch;

PlaneVector linear_current(double t, double x, double y) {
  return {0.5 + 2e-4 * (x - 520000) + 1e-5 * t / 60, -0.3 + 1.5e-4 * (y - 4260000)};
}

struct Run {
  Scenario scenario;
  FlowField flow;
};

Run regrid(const std::string& name, const ModelFixture& f, double half_lon = 0.005, double half_lat = 0.004,
           const std::string& extra = "", const std::string& forecast_lines = "") {
  const auto dir = temp_dir(name);
  write_delft3d((dir / "map.nc").string(), f);
  ScenarioText st = scenario_around_middle(f, (dir / "map.nc").string(), "delft3d", (dir / "out").string(), half_lon, half_lat);
  st.extra = extra;
  st.forecast_extra = forecast_lines;
  write_text(dir / "s.yaml", st.yaml());
  Run run{load_scenario(dir / "s.yaml"), {}};
  run.flow = regrid_forecast(run.scenario, ingest_forecast(run.scenario).forecast);
  return run;
}

// The largest difference from the fixture's current over the nodes away from the model's
// outer ring, where centre values are one-sided; every one of them must be water.
double interior_error(const ModelFixture& f, const FlowField& flow, std::size_t& checked) {
  double worst = 0;
  checked = 0;
  for (std::size_t k = 0; k < flow.times.size(); ++k)
    for (int j = 0; j < flow.grid.ny; ++j)
      for (int i = 0; i < flow.grid.nx; ++i) {
        double r, c;
        model_coordinates(f.grid, flow.grid.x(i), flow.grid.y(j), r, c);
        if (r < 1.5 || c < 1.5 || r > f.grid.rows - 2.5 || c > f.grid.cols - 2.5) continue;
        const std::size_t p = flow.at(k, i, j);
        REQUIRE_FALSE(flow.obstacle[p]);
        const PlaneVector want = f.current(flow.times[k] - kEpoch, flow.grid.x(i), flow.grid.y(j));
        worst = std::max({worst, std::fabs(flow.u_mps[p] - want.x), std::fabs(flow.v_mps[p] - want.y)});
        ++checked;
      }
  return worst;
}

}  // namespace

TEST_CASE("a linear current is recovered on the Cartesian grid within 1e-3 m/s, uniform and rotated grids") {
  for (double rotation : {0.0, 30.0}) {
    ModelFixture f;
    f.grid.rotation_deg = rotation;
    f.times_s = every_10min(3);
    f.current = linear_current;
    const Run run = regrid("rg-linear", f);
    const FlowField& flow = run.flow;
    REQUIRE(flow.crs_wkt.find("32629") != std::string::npos);  // area.crs auto: UTM 29N
    REQUIRE(flow.grid.dx_m == 100);
    std::size_t checked = 0;
    const double worst = interior_error(f, flow, checked);
    INFO("rotation " << rotation << ", worst " << worst);
    REQUIRE(checked > 1000);
    REQUIRE(worst < 1e-3);
  }
}

TEST_CASE("a Delft3D model on Cartesian coordinates (forecast.crs): positions, ALFAS from the x axis, currents") {
  ModelFixture f;
  f.grid.rotation_deg = 30;
  f.grid.origin_x = 680000;  // 180 km east of the central meridian: grid north is 1.3 degrees off true north
  f.times_s = every_10min(3);
  f.current = [](double t, double x, double y) { return linear_current(t, x - 160000, y); };
  f.delft3d_metres = true;
  const Run run = regrid("rg-metres", f, 0.005, 0.004, "", "  crs: EPSG:32629\n");
  std::size_t checked = 0;
  const double worst = interior_error(f, run.flow, checked);
  INFO("worst " << worst);
  REQUIRE(checked > 1000);
  // Taking ALFAS as from true east would be off by 1.3 degrees: about 0.015 m/s here.
  REQUIRE(worst < 1e-3);

  // The same file without forecast.crs, and a lon/lat file with it: one line each, naming the key.
  REQUIRE_THROWS_WITH(regrid("rg-metres-no-crs", f), Catch::Contains("forecast.crs") && Catch::Contains("'XZ'"));
  f.delft3d_metres = false;
  REQUIRE_THROWS_WITH(regrid("rg-degrees-crs", f, 0.005, 0.004, "", "  crs: EPSG:32629\n"),
                      Catch::Contains("forecast.crs") && Catch::Contains("degrees"));
}

TEST_CASE("a rotation or sign error fails: a current along true north stays along true north") {
  // Far from the central meridian (-9) the convergence is large enough to see: lon -6.5.
  ModelFixture f;
  f.grid.origin_x = 730000;
  f.grid.rotation_deg = 30;
  f.times_s = every_10min(3);
  const Projection p("EPSG:32629");
  double lon, lat;
  p.to_geo(f.grid.origin_x, f.grid.origin_y, lon, lat);
  REQUIRE(lon > -6.6);
  const double beta = north_angle(p, lon, lat);  // true north in the plane
  REQUIRE(std::fabs(beta - M_PI / 2) > 0.02);    // 1.4 degrees of convergence at least
  f.current = [&](double, double, double) { return PlaneVector{std::cos(beta), std::sin(beta)}; };
  const Run run = regrid("rg-north", f);
  const FlowField& flow = run.flow;
  const std::size_t p0 = flow.at(0, flow.grid.nx / 2, flow.grid.ny / 2);
  REQUIRE_FALSE(flow.obstacle[p0]);
  REQUIRE(flow.u_mps[p0] == Approx(std::cos(beta)).margin(1e-4));
  REQUIRE(flow.v_mps[p0] == Approx(std::sin(beta)).margin(1e-4));
  REQUIRE(flow.u_mps[p0] < -0.02);  // grid north is east of true north here: the current has a -x part
}

TEST_CASE("land is an obstacle with no current, and water next to it keeps its own current") {
  ModelFixture f;
  f.times_s = every_10min(3);
  f.current = [](double, double, double) { return PlaneVector{0.8, -0.4}; };
  f.land = [](int r, int c) { return r >= 10 && r < 14 && c >= 13 && c < 17; };
  const Run run = regrid("rg-land", f);
  const FlowField& flow = run.flow;
  std::size_t land = 0, water = 0;
  for (int j = 0; j < flow.grid.ny; ++j)
    for (int i = 0; i < flow.grid.nx; ++i) {
      double r, c;
      model_coordinates(f.grid, flow.grid.x(i), flow.grid.y(j), r, c);
      const std::size_t p = flow.at(0, i, j);
      if (r > 9.6 && r < 13.4 && c > 12.6 && c < 16.4) {  // nearer land centres than water ones
        REQUIRE(flow.obstacle[p]);
        REQUIRE(flow.u_mps[p] == 0);
        ++land;
      } else if (!flow.obstacle[p]) {
        REQUIRE(flow.u_mps[p] == Approx(0.8).margin(1e-4));
        REQUIRE(flow.v_mps[p] == Approx(-0.4).margin(1e-4));
        ++water;
      }
    }
  REQUIRE(land >= 4);
  REQUIRE(water > 50);
}

TEST_CASE("a drying cell is an obstacle while dry, and shallow water under vehicle.min_depth_m too") {
  ModelFixture f;
  f.times_s = every_10min(3);
  f.dry = [](double t, int r, int c) { return r == 12 && c == 15 && t >= 7200; };
  // A bank 2.5 m deep at rows 6..8 under a tide falling from +1 m to -1 m.
  f.depth = [](int r, int) { return r >= 6 && r <= 8 ? 2.5 : 10.0; };
  f.level = [](double t) { return 1.0 - 2.0 * t / 10800; };
  const Run run = regrid("rg-dry", f, 0.012, 0.009, "vehicle:\n  min_depth_m: 2.0\n");
  const FlowField& flow = run.flow;
  const Projection p("EPSG:32629");
  auto node_at = [&](double r, double c) {
    const PlaneVector q = grid_point(f.grid, r, c);
    return std::pair<int, int>{int(std::lround(flow.grid.fi(q.x))), int(std::lround(flow.grid.fj(q.y)))};
  };
  const auto [di, dj] = node_at(12, 15);
  const auto [bi, bj] = node_at(7, 15);
  for (std::size_t k = 0; k < flow.times.size(); ++k) {
    const double t = flow.times[k] - kEpoch;
    INFO("t = " << t);
    REQUIRE(flow.obstacle[flow.at(k, di, dj)] == (t >= 7200 ? 1 : 0));
    // Water depth on the bank: 2.5 + level, below 2 m once the level is under -0.5 m.
    const double level = 1.0 - 2.0 * t / 10800;
    if (std::fabs(2.5 + level - 2.0) > 0.05) REQUIRE(flow.obstacle[flow.at(k, bi, bj)] == (2.5 + level < 2.0 ? 1 : 0));
  }
}

TEST_CASE("nodes outside the model grid are obstacles") {
  ModelFixture f;
  f.grid.rows = 10, f.grid.cols = 10;
  f.times_s = every_10min(3);
  const Run run = regrid("rg-outside", f, 0.01, 0.008);
  const FlowField& flow = run.flow;
  std::size_t outside = 0, inside = 0;
  for (int j = 0; j < flow.grid.ny; ++j)
    for (int i = 0; i < flow.grid.nx; ++i) {
      double r, c;
      model_coordinates(f.grid, flow.grid.x(i), flow.grid.y(j), r, c);
      const bool in = r >= 0 && c >= 0 && r <= 9 && c <= 9;
      if (std::fabs(r) < 0.01 || std::fabs(c) < 0.01 || std::fabs(r - 9) < 0.01 || std::fabs(c - 9) < 0.01) continue;
      REQUIRE(flow.obstacle[flow.at(0, i, j)] == (in ? 0 : 1));
      (in ? inside : outside) += 1;
    }
  REQUIRE(outside > 100);
  REQUIRE(inside > 50);
}
