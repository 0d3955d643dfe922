// Delft3D-FLOW map files through tideplan-ingest's library: staggered currents along rotated
// grid directions back to east/north, packing and fill values, drying cells, several files
// joined along time, 3-D layers weighed by THICK, only the needed span read, and the low-tide
// window start.
#include <catch2/catch.hpp>

#include <netcdf.h>

#include <cmath>

#include "core/errors.hpp"
#include "io/stages/ingest_stage.hpp"
#include "io/scenario/scenario.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/model_fixtures.hpp"
#include "tests/support/scenario_text.hpp"

using namespace tideplan;
using namespace tideplan::test;

namespace {

const UtcSeconds kEpoch = kFixtureEpoch;

// A linear current in the plane: bilinear interpolation and face averaging are exact for it,
// and a staggering or rotation error shows.
PlaneVector linear_current(double t, double x, double y) {
  return {0.5 + 2e-4 * (x - 520000) + 1e-5 * t / 60, -0.3 + 1.5e-4 * (y - 4260000)};
}

Scenario scenario_for(const std::filesystem::path& dir, const std::string& forecast, const ModelFixture& f,
                      const std::string& window_start = "2018-09-10T01:00Z", const std::string& window_extra = "") {
  ScenarioText st = scenario_around_middle(f, forecast, "delft3d", (dir / "out").string());
  st.window_start = window_start;
  st.window_extra = window_extra;
  write_text(dir / "s.yaml", st.yaml());
  return load_scenario(dir / "s.yaml");
}

}  // namespace

TEST_CASE("a linear current on uniform and 30-degree-rotated Delft3D grids comes back east/north at the centres") {
  for (double rotation : {0.0, 30.0}) {
    const auto dir = temp_dir("d3d-rot");
    ModelFixture f;
    f.grid.rotation_deg = rotation;
    f.times_s = every_10min(3);
    f.current = linear_current;
    write_delft3d((dir / "map.nc").string(), f);
    const ForecastArtefact a = ingest_forecast(scenario_for(dir, (dir / "map.nc").string(), f));
    INFO("rotation " << rotation);
    REQUIRE(a.forecast.times.size() == 13);  // 01:00 to 03:00
    REQUIRE(centre_current_error(f, a.forecast, 1, Centres::with_wet_neighbours) < 1e-4);
    // Interior cells are wet, the outer ring too (at least one face open).
    std::size_t wet = 0;
    for (auto w : a.forecast.state.wet) wet += w;
    REQUIRE(wet == a.forecast.state.wet.size());
  }
}

TEST_CASE("ALFAS is the angle from true east to the xi axis, counter-clockwise (sign pinned)") {
  const auto dir = temp_dir("d3d-alfas");
  ModelFixture f;
  f.grid.rows = 4, f.grid.cols = 4;
  f.times_s = {0, 3600, 7200, 10800};
  write_delft3d((dir / "map.nc").string(), f);
  {
    // Overwrite ALFAS with 90 degrees and U1 with 1 m/s, V1 with 0: xi points north.
    int id;
    REQUIRE(nc_open((dir / "map.nc").c_str(), NC_WRITE, &id) == NC_NOERR);
    int v;
    std::vector<float> alfas(16, 90.0f), u(4 * 16, 1.0f), w(4 * 16, 0.0f);
    REQUIRE(nc_inq_varid(id, "ALFAS", &v) == NC_NOERR);
    REQUIRE(nc_put_var_float(id, v, alfas.data()) == NC_NOERR);
    REQUIRE(nc_inq_varid(id, "U1", &v) == NC_NOERR);
    REQUIRE(nc_put_var_float(id, v, u.data()) == NC_NOERR);
    REQUIRE(nc_inq_varid(id, "V1", &v) == NC_NOERR);
    REQUIRE(nc_put_var_float(id, v, w.data()) == NC_NOERR);
    std::vector<int> open(4 * 16, 1);
    REQUIRE(nc_inq_varid(id, "KFU", &v) == NC_NOERR);
    REQUIRE(nc_put_var_int(id, v, open.data()) == NC_NOERR);
    REQUIRE(nc_close(id) == NC_NOERR);
  }
  const ForecastArtefact a = ingest_forecast(scenario_for(dir, (dir / "map.nc").string(), f));
  for (std::size_t p = 0; p < a.forecast.state.wet.size(); ++p) {
    REQUIRE(a.forecast.state.east_mps[p] == Approx(0).margin(1e-6));
    REQUIRE(a.forecast.state.north_mps[p] == Approx(1).margin(1e-6));
  }
}

TEST_CASE("packed currents (scale_factor, add_offset, _FillValue) and land cells") {
  const auto dir = temp_dir("d3d-pack");
  ModelFixture f;
  f.grid.rotation_deg = 30;
  f.current = linear_current;
  f.pack_currents = true;
  f.times_s = every_10min(3);
  f.land = [](int r, int c) { return r >= 10 && r < 14 && c >= 12 && c < 16; };
  write_delft3d((dir / "map.nc").string(), f);
  const ForecastArtefact a = ingest_forecast(scenario_for(dir, (dir / "map.nc").string(), f));
  const ModelForecast& m = a.forecast;
  // Quantised to 1e-4 m/s; away from land every face is a number.
  REQUIRE(centre_current_error(f, m, 1, Centres::with_wet_neighbours) < 2e-4);
  for (std::size_t k = 0; k < m.times.size(); ++k) {
    REQUIRE_FALSE(m.state.wet[k * m.grid.size() + m.grid.index(11, 13)]);
    REQUIRE(m.state.wet[k * m.grid.size() + m.grid.index(11, 11)]);
  }
  REQUIRE_FALSE(m.grid.in_domain[m.grid.index(12, 14)]);
}

TEST_CASE("a cell whose faces all close dries at those times only") {
  const auto dir = temp_dir("d3d-dry");
  ModelFixture f;
  f.times_s = every_10min(3);
  f.dry = [](double t, int r, int c) { return r == 12 && c == 15 && t >= 7200; };
  write_delft3d((dir / "map.nc").string(), f);
  const ForecastArtefact a = ingest_forecast(scenario_for(dir, (dir / "map.nc").string(), f));
  const ModelForecast& m = a.forecast;
  for (std::size_t k = 0; k < m.times.size(); ++k) {
    const bool dry = m.times[k] - kEpoch >= 7200;
    INFO("time " << m.times[k] - kEpoch);
    REQUIRE(m.state.wet[k * m.grid.size() + m.grid.index(12, 15)] == (dry ? 0 : 1));
    REQUIRE(m.state.wet[k * m.grid.size() + m.grid.index(12, 14)] == 1);
  }
}

TEST_CASE("3-D runs: THICK weighs the layers of depth_average, and a depth interpolates between layer centres") {
  ModelFixture f;
  f.current = linear_current;
  f.times_s = every_10min(3);
  f.delft3d_thick = {0.1, 0.2, 0.3, 0.4};  // currents 1, 1/2, 1/3, 1/4 of `current` from the surface down
  auto ingest_layer = [&](const std::string& name, const std::string& layer, bool with_thick) {
    const auto dir = temp_dir(name);
    ModelFixture g = f;
    if (!with_thick) g.delft3d_thick = {0.25, 0.25, 0.25, 0.25};
    write_delft3d((dir / "map.nc").string(), g);
    if (!with_thick) {  // the same file without THICK: the reader must fall back to equal layers
      int id, var;
      REQUIRE(nc_open((dir / "map.nc").c_str(), NC_WRITE, &id) == NC_NOERR);
      REQUIRE(nc_redef(id) == NC_NOERR);
      REQUIRE(nc_inq_varid(id, "THICK", &var) == NC_NOERR);
      REQUIRE(nc_rename_var(id, var, "THICK_unused") == NC_NOERR);
      REQUIRE(nc_close(id) == NC_NOERR);
    }
    ScenarioText st = scenario_around_middle(f, (dir / "map.nc").string(), "delft3d", (dir / "out").string());
    st.forecast_extra = "  current_layer: " + layer + "\n";
    write_text(dir / "s.yaml", st.yaml());
    return ingest_forecast(load_scenario(dir / "s.yaml")).forecast;
  };
  auto error = [&](const ModelForecast& m, double share) {
    return centre_current_error(f, m, share, Centres::with_wet_neighbours);
  };
  REQUIRE(error(ingest_layer("d3d-thick-surface", "surface", true), 1.0) < 1e-5);
  // Shares 0.1, 0.2, 0.3, 0.4 of currents 1, 1/2, 1/3, 1/4: 0.1 each, 0.4 in all.
  REQUIRE(error(ingest_layer("d3d-thick-average", "depth_average", true), 0.4) < 1e-5);
  // A 10 m column: layer centres 0.5, 2, 4.5 and 8 m down; 3 m is 0.4 of the way from the
  // second to the third: 0.6 / 2 + 0.4 / 3.
  REQUIRE(error(ingest_layer("d3d-thick-depth", "3m", true), 0.6 / 2 + 0.4 / 3) < 1e-5);
  // Without THICK the layers are equal: (1 + 1/2 + 1/3 + 1/4) / 4.
  REQUIRE(error(ingest_layer("d3d-no-thick", "depth_average", false), (1 + 0.5 + 1.0 / 3 + 0.25) / 4) < 1e-5);
}

TEST_CASE("only the span the window needs is read") {
  const auto dir = temp_dir("d3d-span");
  ModelFixture f;
  f.times_s = every_10min(24);
  write_delft3d((dir / "map.nc").string(), f);
  const Scenario s = scenario_for(dir, (dir / "map.nc").string(), f, "2018-09-10T06:05Z");
  const ForecastArtefact a = ingest_forecast(s);
  // 06:05 + 2 h: from the sample at 06:00 to the one at 08:10.
  REQUIRE(a.forecast.times.front() == kEpoch + 6 * 3600);
  REQUIRE(a.forecast.times.back() == kEpoch + 8 * 3600 + 600);
  REQUIRE(a.forecast.times.size() == 14);
  REQUIRE(a.forecast.state.wet.size() == 14 * a.forecast.grid.size());
}

TEST_CASE("daily files are joined along time and the newest file wins where they overlap") {
  const auto dir = temp_dir("d3d-join");
  ModelFixture day1, day2;
  day1.times_s = every_10min(4);  // 00:00 to 04:00
  day1.current = [](double, double, double) { return PlaneVector{0.1, 0}; };
  day2.times_s.clear();
  for (double s = 3 * 3600; s <= 8 * 3600; s += 600) day2.times_s.push_back(s);  // 03:00 to 08:00
  day2.current = [](double, double, double) { return PlaneVector{0.9, 0}; };
  write_delft3d((dir / "map-2.nc").string(), day2);  // names in the other order than times
  write_delft3d((dir / "map-1.nc").string(), day1);
  const Scenario s = scenario_for(dir, (dir / "map-*.nc").string(), day1, "2018-09-10T02:00Z", "");
  Scenario longer = s;
  longer.window.duration_s = 4 * 3600;
  const ForecastArtefact a = ingest_forecast(longer);
  const ModelForecast& m = a.forecast;
  REQUIRE(m.sources.size() == 2);
  REQUIRE(m.times.size() == 25);  // 02:00 to 06:00, no time twice
  const Projection p(day1.grid.crs);
  for (std::size_t k = 0; k < m.times.size(); ++k) {
    const double speed = std::hypot(m.state.east_mps[k * m.grid.size()], m.state.north_mps[k * m.grid.size()]);
    INFO("time " << (m.times[k] - kEpoch) / 3600 << " h");
    REQUIRE(speed == Approx(m.times[k] - kEpoch >= 3 * 3600 ? 0.9 : 0.1).margin(1e-5));
  }
}

TEST_CASE("window.start: low_tide is the first water-level minimum after low_tide_after, between samples") {
  const auto dir = temp_dir("d3d-lowtide");
  ModelFixture f;
  f.times_s = every_10min(30);
  const double period = 44712, low = 5 * 3600 + 3 * 60 + 20;  // a low water at 05:03:20, not on a sample
  f.level = [&](double t) { return -1.5 * std::cos(2 * M_PI * (t - low) / period); };
  write_delft3d((dir / "map.nc").string(), f);
  const ModelGeometry g = model_geometry(f.grid);
  char station[200];
  std::snprintf(station, sizeof station, "  low_tide_after: 2018-09-10T01:00Z\n  tide_station:\n    lon: %.6f\n    lat: %.6f\n",
                g.lon[40], g.lat[40]);
  const ForecastArtefact a = ingest_forecast(scenario_for(dir, (dir / "map.nc").string(), f, "low_tide", station));
  REQUIRE(a.window_start.has_value());
  REQUIRE(*a.window_start == Approx(kEpoch + low).margin(5));
  // The next low water, 12.42 h later, when searching after the first.
  const ForecastArtefact b = ingest_forecast(scenario_for(dir, (dir / "map.nc").string(), f, "low_tide",
                                                          std::string(station).replace(29, 5, "06:00")));
  REQUIRE(*b.window_start == Approx(kEpoch + low + period).margin(5));
  REQUIRE(b.forecast.times.front() <= *b.window_start);
  REQUIRE(b.forecast.times.front() > *b.window_start - 600);
}
