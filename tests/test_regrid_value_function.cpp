// End to end through the model layouts: V of exact case 2 (a spatially uniform tidal current,
// docs: reference exact solutions) computed through a ROMS fixture rotated by 30 degrees and
// a Delft3D fixture rotated by -20 degrees, ingested and regridded, stays within 1.5 x the
// error of the same case written directly as flow.nc.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/solver/value_solver.hpp"
#include "io/artefacts/flow_artefact.hpp"
#include "io/stages/ingest_stage.hpp"
#include "io/stages/regrid_stage.hpp"
#include "io/scenario/place.hpp"
#include "io/scenario/scenario.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/model_fixtures.hpp"
#include "tests/support/scenario_text.hpp"

using namespace tideplan;
using namespace tideplan::test;

namespace {

const double kPeriod = 44712, kSpeed = 1, kRadius = 100;

// w(t) = (0.6 sin(2 pi t / P), 0.2) m/s along the plane's axes, t from the fixture epoch.
PlaneVector tide(double t) { return {0.6 * std::sin(2 * M_PI * t / kPeriod), 0.2}; }

// Exact V (case 2): the first T with |c - x - W(t, T)| <= r T + R, by scanning then bisection.
double exact_value(double t, double x, double y, double cx, double cy) {
  auto gap = [&](double T) {
    const double wx = 0.6 * kPeriod / (2 * M_PI) * (std::cos(2 * M_PI * t / kPeriod) - std::cos(2 * M_PI * (t + T) / kPeriod));
    const double wy = 0.2 * T;
    return std::hypot(cx - x - wx, cy - y - wy) - kSpeed * T - kRadius;
  };
  if (gap(0) <= 0) return 0;
  double lo = 0, hi = 0;
  for (hi = 5; gap(hi) > 0; hi += 5) lo = hi;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (gap(mid) > 0 ? lo : hi) = mid;
  }
  return hi;
}

struct Errors {
  double mean = 0, max = 0;
  std::size_t points = 0;
};

Errors value_errors(const FlowField& flow, const TargetDisc& target, const DepartureWindow& window) {
  const ValueFunction vf = solve_value_function(flow, target, kSpeed, window, SolverSettings::preset("default"));
  Errors e;
  for (std::size_t k = 0; k < vf.departures.size(); ++k)
    for (int j = 0; j < vf.grid.ny; ++j)
      for (int i = 0; i < vf.grid.nx; ++i) {
        const float v = vf.at(k, i, j);
        const double t = vf.departures[k] - kFixtureEpoch;
        const double want = exact_value(t, vf.grid.x(i), vf.grid.y(j), target.x_m, target.y_m);
        if (!vf.reachable(v) || vf.departures[k] + want > window.start + 0.9 * (window.horizon_end - window.start)) continue;
        e.mean += std::fabs(v - want);
        e.max = std::max(e.max, std::fabs(v - want));
        ++e.points;
      }
  e.mean /= double(e.points);
  return e;
}

struct Pipeline {
  Scenario scenario;
  FlowField flow;
};

Pipeline through_layout(const std::string& layout, double rotation_deg) {
  const auto dir = temp_dir("vf-" + layout);
  ModelFixture f;
  f.grid.rows = f.grid.cols = 50;
  f.grid.rotation_deg = rotation_deg;
  // The model square (4.9 km a side) centred on the box's centre, (522500, 4262500).
  const double a = rotation_deg * M_PI / 180;
  f.grid.origin_x = 522500 - 2450 * (std::cos(a) - std::sin(a));
  f.grid.origin_y = 4262500 - 2450 * (std::sin(a) + std::cos(a));
  f.times_s = every_10min(4);
  f.current = [](double t, double, double) { return tide(t); };
  const std::string model = (dir / "model.nc").string();
  if (layout == "roms") write_roms(model, f);
  else write_delft3d(model, f);
  // A 3 km square inside both grids, the target near its east side.
  const Projection p("EPSG:32629");
  double lon0, lat0, lon1, lat1, tlon, tlat;
  p.to_geo(521000, 4261000, lon0, lat0);
  p.to_geo(524000, 4264000, lon1, lat1);
  p.to_geo(523600, 4262500, tlon, tlat);
  ScenarioText st;
  st.forecast = model;
  st.layout = layout;
  st.work_dir = (dir / "out").string();
  st.lon_min = lon0, st.lon_max = lon1, st.lat_min = lat0, st.lat_max = lat1;
  st.target_lon = tlon, st.target_lat = tlat;
  st.window_start = "2018-09-10T01:00Z";
  st.duration = "1h";
  st.window_extra = "  arrival_margin: 2h\n";
  st.extra = "area:\n  crs: EPSG:32629\n";
  std::string yaml = st.yaml();
  yaml = yaml.substr(0, yaml.size() - st.extra.size());  // area.crs goes into the area section
  yaml.insert(yaml.find("area:\n") + 6, "  crs: EPSG:32629\n");
  write_text(dir / "s.yaml", yaml);
  Pipeline run{load_scenario(dir / "s.yaml"), {}};
  run.flow = regrid_forecast(run.scenario, ingest_forecast(run.scenario).forecast);
  return run;
}

}  // namespace

TEST_CASE("V of a uniform tidal current through rotated ROMS and Delft3D fixtures is as good as flow.nc written directly") {
  const Pipeline roms = through_layout("roms", 30);
  const Pipeline d3d = through_layout("delft3d", -20);
  REQUIRE(roms.flow.grid.same_as(d3d.flow.grid));
  for (const auto* run : {&roms, &d3d})
    for (auto o : run->flow.obstacle) REQUIRE(o == 0);  // the box lies inside both models

  // The same case written directly as flow.nc, on the same grid and times.
  FlowField direct = roms.flow;
  for (std::size_t k = 0; k < direct.times.size(); ++k) {
    const PlaneVector w = tide(direct.times[k] - kFixtureEpoch);
    std::fill_n(direct.u_mps.begin() + k * direct.grid.size(), direct.grid.size(), float(w.x));
    std::fill_n(direct.v_mps.begin() + k * direct.grid.size(), direct.grid.size(), float(w.y));
  }
  const auto dir = temp_dir("vf-direct");
  write_flow(dir / "flow.nc", direct, {"test", "vf", ""});
  const FlowField written = read_flow(dir / "flow.nc");

  const PlanePoint c = place_to_plane(roms.scenario.target.centre, written.crs_wkt);
  const TargetDisc target{c.x_m, c.y_m, kRadius};
  const DepartureWindow window = DepartureWindow::from_duration(roms.scenario.window.start, 3600, 600, 7200);
  const Errors e_direct = value_errors(written, target, window);
  const Errors e_roms = value_errors(roms.flow, target, window);
  const Errors e_d3d = value_errors(d3d.flow, target, window);
  INFO("mean |V - exact|: direct " << e_direct.mean << " s, ROMS " << e_roms.mean << " s, Delft3D " << e_d3d.mean
                                   << " s; max " << e_direct.max << ", " << e_roms.max << ", " << e_d3d.max);
  REQUIRE(e_direct.points > 1000);
  REQUIRE(e_roms.points == e_direct.points);
  REQUIRE(e_roms.mean <= 1.5 * e_direct.mean);
  REQUIRE(e_d3d.mean <= 1.5 * e_direct.mean);
  REQUIRE(e_roms.max <= 1.5 * e_direct.max);
  REQUIRE(e_d3d.max <= 1.5 * e_direct.max);
  WARN("V error (mean/max s): direct " << e_direct.mean << "/" << e_direct.max << ", ROMS " << e_roms.mean << "/"
                                       << e_roms.max << ", Delft3D " << e_d3d.mean << "/" << e_d3d.max);
}
