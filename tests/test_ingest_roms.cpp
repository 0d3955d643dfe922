// ROMS files through ingest and regrid: u/v on the C-grid's u- and v-points along a rotated
// grid, angle in radians (sign pinned), land and time-varying wet/dry masks, s-layers, and the
// current on the Cartesian grid.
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
  return {-0.4 + 2e-4 * (x - 520000) + 1e-5 * t / 60, 0.6 - 1.5e-4 * (y - 4260000)};
}

Scenario roms_scenario(const std::filesystem::path& dir, const ModelFixture& f, const std::string& layer = "surface") {
  write_roms((dir / "roms.nc").string(), f);
  ScenarioText st = scenario_around_middle(f, (dir / "roms.nc").string(), "roms", (dir / "out").string());
  st.forecast_extra = "  current_layer: " + layer + "\n";
  write_text(dir / "s.yaml", st.yaml());
  return load_scenario(dir / "s.yaml");
}

}  // namespace

TEST_CASE("ROMS: a linear current on a 30-degree-rotated C-grid comes back east/north and on the Cartesian grid") {
  const auto dir = temp_dir("roms-rot");
  ModelFixture f;
  f.grid.rotation_deg = 30;
  f.times_s = every_10min(3);
  f.current = linear_current;
  const Scenario s = roms_scenario(dir, f);
  const ForecastArtefact a = ingest_forecast(s);
  REQUIRE(a.forecast.times.size() == 13);
  REQUIRE(centre_current_error(f, a.forecast, 1, Centres::off_the_edge) < 1e-4);
  const FlowField flow = regrid_forecast(s, a.forecast);
  double worst = 0;
  std::size_t checked = 0;
  for (std::size_t k = 0; k < flow.times.size(); ++k)
    for (int j = 0; j < flow.grid.ny; ++j)
      for (int i = 0; i < flow.grid.nx; ++i) {
        const std::size_t p = flow.at(k, i, j);
        if (flow.obstacle[p]) continue;
        const PlaneVector want = linear_current(flow.times[k] - kFixtureEpoch, flow.grid.x(i), flow.grid.y(j));
        worst = std::max({worst, std::fabs(flow.u_mps[p] - want.x), std::fabs(flow.v_mps[p] - want.y)});
        ++checked;
      }
  INFO("worst " << worst);
  REQUIRE(checked > 1000);
  REQUIRE(worst < 1e-3);
}

TEST_CASE("ROMS angle is radians from true east to xi, counter-clockwise (sign pinned)") {
  const auto dir = temp_dir("roms-angle");
  ModelFixture f;
  f.grid.rows = 5, f.grid.cols = 5;
  f.times_s = every_10min(3);
  const Scenario s = roms_scenario(dir, f);
  int id, v;
  REQUIRE(nc_open((dir / "roms.nc").c_str(), NC_WRITE, &id) == NC_NOERR);
  std::vector<double> angle(25, M_PI / 2), u(19 * 20, 1.0), w(19 * 20, 0.0);
  REQUIRE(nc_inq_varid(id, "angle", &v) == NC_NOERR);
  REQUIRE(nc_put_var_double(id, v, angle.data()) == NC_NOERR);
  REQUIRE(nc_inq_varid(id, "u", &v) == NC_NOERR);
  REQUIRE(nc_put_var_double(id, v, u.data()) == NC_NOERR);
  REQUIRE(nc_inq_varid(id, "v", &v) == NC_NOERR);
  REQUIRE(nc_put_var_double(id, v, w.data()) == NC_NOERR);
  REQUIRE(nc_close(id) == NC_NOERR);
  const ForecastArtefact a = ingest_forecast(s);
  for (std::size_t p = 0; p < a.forecast.state.wet.size(); ++p) {
    REQUIRE(a.forecast.state.east_mps[p] == Approx(0).margin(1e-9));
    REQUIRE(a.forecast.state.north_mps[p] == Approx(1).margin(1e-9));
  }
}

TEST_CASE("ROMS s-layers: surface is the last s_rho, depth_average weighs the layers") {
  ModelFixture f;
  f.times_s = every_10min(3);
  f.roms_layers = 3;  // factors 0.25, 0.5, 1 from the bottom up; equal layers without s_w
  const auto d1 = temp_dir("roms-surface");
  REQUIRE(centre_current_error(f, ingest_forecast(roms_scenario(d1, f, "surface")).forecast, 1, Centres::off_the_edge) < 1e-4);
  const auto d2 = temp_dir("roms-average");
  REQUIRE(centre_current_error(f, ingest_forecast(roms_scenario(d2, f, "depth_average")).forecast, 1.75 / 3, Centres::off_the_edge) < 1e-4);
  // 5 m below the surface of a 10 m column of three equal layers: the middle layer's centre.
  const auto d3 = temp_dir("roms-depth");
  REQUIRE(centre_current_error(f, ingest_forecast(roms_scenario(d3, f, "5m")).forecast, 0.5, Centres::off_the_edge) < 1e-4);
}

TEST_CASE("ROMS s-coordinates, Vtransform 1 and 2: a current at a depth from the rho levels, to 1e-3 m/s") {
  // A stretched grid (Song-Haidvogel, theta_s 6, theta_b 0.4) of 6 levels in 20 m of water
  // with the tide 0.8 m up, and a current falling linearly with depth: at a travel depth the
  // levels around it give the analytic value exactly where they are placed right (taken midway
  // between the w levels instead, they err by up to 6.8e-3 m/s here).
  for (int vt : {1, 2}) {
    ModelFixture f;
    f.times_s = every_10min(3);
    f.roms_layers = 6;
    f.roms_s = ModelFixture::RomsSCoordinates{vt, vt == 1 ? 5.0 : 10.0, 6.0};
    f.depth = [](int, int) { return 20.0; };
    f.level = [](double) { return 0.8; };
    f.roms_profile = [](double depth_m) { return 1 - 0.04 * depth_m; };
    for (double depth : {3.0, 7.5, 14.0}) {
      const auto d = temp_dir("roms-s-" + std::to_string(vt) + "-" + std::to_string(int(depth)));
      char layer[16];
      std::snprintf(layer, sizeof layer, "%gm", depth);
      const double want = 1 - 0.04 * depth;
      const double e = centre_current_error(f, ingest_forecast(roms_scenario(d, f, layer)).forecast, want, Centres::off_the_edge);
      std::printf("ROMS Vtransform %d, %s: error %.2e m/s\n", vt, layer, e);
      CHECK(e < 1e-3);
    }
  }
}

TEST_CASE("ROMS land (mask_rho) is neither wet nor given a current") {
  const auto dir = temp_dir("roms-land");
  ModelFixture f;
  f.times_s = every_10min(3);
  f.land = [](int r, int c) { return r >= 8 && r < 12 && c >= 10 && c < 14; };
  const ForecastArtefact a = ingest_forecast(roms_scenario(dir, f));
  const ModelForecast& m = a.forecast;
  REQUIRE_FALSE(m.grid.in_domain[m.grid.index(9, 11)]);
  REQUIRE_FALSE(m.state.wet[m.grid.index(9, 11)]);
  REQUIRE(m.state.east_mps[m.grid.index(9, 11)] == 0);
  REQUIRE(m.state.wet[m.grid.index(9, 9)]);
  REQUIRE(centre_current_error(f, m, 1, Centres::off_the_edge) < 0.03);  // one-sided next to land, exact elsewhere
}

TEST_CASE("ROMS wet/dry masks: a cell dries at those times only, its faces carry no current, and regrid closes it") {
  const auto dir = temp_dir("roms-wetdry");
  ModelFixture f;
  f.grid.rotation_deg = 30;
  f.times_s = every_10min(3);
  f.roms_wetdry = true;  // uniform current: one-sided face means next to the dry patch stay exact
  auto dry_patch = [](int r, int c) { return r >= 10 && r < 13 && c >= 11 && c < 14; };
  f.dry = [&](double t, int r, int c) { return t >= 3600 && t < 5400 && dry_patch(r, c); };
  const Scenario s = roms_scenario(dir, f);
  const ModelForecast m = ingest_forecast(s).forecast;
  std::size_t dried = 0;
  for (std::size_t k = 0; k < m.times.size(); ++k) {
    const double t = m.times[k] - kFixtureEpoch;
    const bool dry = t >= 3600 && t < 5400;
    INFO("time " << t);
    REQUIRE(m.state.wet[k * m.grid.size() + m.grid.index(11, 12)] == (dry ? 0 : 1));
    REQUIRE(m.state.wet[k * m.grid.size() + m.grid.index(11, 14)] == 1);
    dried += dry;
  }
  REQUIRE(dried >= 3);
  // The zeros ROMS writes on dry faces would pull the neighbours' mean towards 0 by up to 0.27 m/s.
  REQUIRE(centre_current_error(f, m, 1, Centres::off_the_edge) < 1e-5);

  const FlowField flow = regrid_forecast(s, m);
  const PlaneVector centre = grid_point(f.grid, 11, 12);
  int ni = 0, nj = 0;
  double best = 1e300;
  for (int j = 0; j < flow.grid.ny; ++j)
    for (int i = 0; i < flow.grid.nx; ++i) {
      const double d = std::hypot(flow.grid.x(i) - centre.x, flow.grid.y(j) - centre.y);
      if (d < best) best = d, ni = i, nj = j;
    }
  REQUIRE(best < 60);
  for (std::size_t k = 0; k < flow.times.size(); ++k) {
    const double t = flow.times[k] - kFixtureEpoch;
    INFO("time " << t);
    REQUIRE(flow.obstacle[flow.at(k, ni, nj)] == (t >= 3600 && t < 5400 ? 1 : 0));
  }
}
