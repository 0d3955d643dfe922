// The derive stage end to end: flow.nc and value.nc written by the io layer, tideplan-derive
// run as an executable, maps.nc read back and checked against an exact answer (uniform steady
// current, case 1 of the reference solutions).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "core/solver/value_solver.hpp"
#include "io/artefacts/flow_artefact.hpp"
#include "io/artefacts/maps_artefact.hpp"
#include "io/artefacts/value_artefact.hpp"
#include "tests/support/fixtures.hpp"

using namespace tideplan;
namespace fs = std::filesystem;

namespace {

constexpr double kU = 0.3, kV = -0.1;
const TargetDisc kTarget{4000, 2500, 100};

// Writes flow.nc and value.nc (speeds 1.0 and 0.7) of a uniform steady current on a 5 km grid.
fs::path prepare(const std::string& name) {
  const fs::path work = test::temp_dir(name);
  const UtcSeconds t0 = *parse_iso8601("2020-01-01T00:00Z");
  FlowField flow = test::uniform_flow(51, 51, 100.0, {t0, t0 + 6 * 3600.0}, [](double) {
    return std::pair<double, double>{kU, kV};
  });
  write_flow(work / "flow.nc", flow, {"test", name, ""});
  const DepartureWindow w = DepartureWindow::from_duration(t0, 3 * 3600.0, 600, 3 * 3600.0);
  ValueArtefact a;
  a.target = kTarget;
  SolverSettings settings;
  for (double r : {1.0, 0.7}) a.by_speed.push_back(solve_value_function(flow, kTarget, r, w, settings));
  write_values(work / "value.nc", a, {"test", name, ""});
  return work;
}

std::string scenario_text(const fs::path& work, const std::string& extra) {
  return "work_dir: " + work.string() +
         "\n"
         "target: {x_m: 4000, y_m: 2500, radius_m: 100}\n"
         "window: {start: 2020-01-01T00:00Z, duration: 3h, departure_step: 10min, arrival_margin: 3h}\n"
         "deployment:\n"
         "  isochrone_departures: [2020-01-01T01:00Z]\n"
         "  isochrone_step: 30min\n"
         "rendezvous:\n"
         "  - name: same-time\n"
         "    leader: {x_m: 1000, y_m: 2500, departure: 2020-01-01T00:30Z}\n"
         "    band: 10min\n"
         "    followers:\n"
         "      - {name: auv-2, departure: same, start: {x_m: 2500, y_m: 4000}}\n"
         "  - name: free-time\n"
         "    leader: {x_m: 1000, y_m: 1000, departure: 2020-01-01T00:00Z}\n"
         "    followers:\n"
         "      - {name: slow, speed_mps: 0.7, departure: free, start: {x_m: 3000, y_m: 1500}}\n" +
         extra;
}

double exact_V(double x, double y, double r) {
  return arrival_time_uniform(kTarget.x_m - x, kTarget.y_m - y, kU, kV, r, kTarget.radius_m);
}

}  // namespace

TEST_CASE("derive writes maps.nc whose maps and trajectories match the exact uniform-current answers") {
  const fs::path work = prepare("derive-stage");
  test::write_text(work / "s.yaml", scenario_text(work, ""));
  const auto run = test::run_stage_exe("tideplan-derive", "--scenario " + (work / "s.yaml").string());
  INFO(run.output);
  REQUIRE(run.status == 0);
  const MapsArtefact m = read_maps(work / "maps.nc");
  const PlaneGrid& g = m.grid;
  REQUIRE(g.nx == 51);
  for (const char* name : {"deploy_time", "time_to_target", "arrival_time", "velocity_gain", "path_length"})
    REQUIRE(m.layer(name));
  const std::vector<double>& deploy_time = m.layer("deploy_time")->values;
  const std::vector<double>& time_to_target = m.layer("time_to_target")->values;
  const std::vector<double>& arrival_time = m.layer("arrival_time")->values;
  const std::vector<double>& velocity_gain = m.layer("velocity_gain")->values;
  const UtcSeconds t0 = *parse_iso8601("2020-01-01T00:00Z");

  // A steady current: V(t*) is the exact V whatever t*; the gain of the straight path to the
  // contact point p on the disc is |x - p| / (r V) - 1.
  int checked = 0, opposed = 0;
  for (int j = 2; j < g.ny; j += 6)
    for (int i = 2; i < g.nx; i += 6) {
      const std::size_t p = g.index(i, j);
      const double x = g.x(i), y = g.y(j);
      if (kTarget.distance_to_centre(x, y) < 1000) continue;  // relative errors of V grow near the disc
      const double V = exact_V(x, y, 1.0);
      REQUIRE(std::isfinite(time_to_target[p]));
      // The maps carry the solver's V, whose own error on this 100 m grid reaches ~1.2 % at
      // 1-2 km from the disc; the trajectories below are held to 1 % of the exact answer.
      CHECK(std::fabs(time_to_target[p] - V) <= 0.015 * V);
      CHECK(std::fabs(arrival_time[p] - (deploy_time[p] + time_to_target[p])) < 1e-3);
      const double ax = x + kU * V, ay = y + kV * V;
      const double dd = std::hypot(kTarget.x_m - ax, kTarget.y_m - ay);
      const double px = kTarget.x_m - kTarget.radius_m * (kTarget.x_m - ax) / dd;
      const double py = kTarget.y_m - kTarget.radius_m * (kTarget.y_m - ay) / dd;
      const double gain = std::hypot(px - x, py - y) / V - 1;
      CHECK(std::fabs(velocity_gain[p] - gain) < 0.02);
      if (gain < -0.05) {  // the current opposes: the map says so too
        CHECK(velocity_gain[p] < 0);
        ++opposed;
      }
      ++checked;
    }
  CHECK(checked > 40);
  CHECK(opposed > 5);
  CHECK(m.gain_paths_lost == 0);

  // Isochrone raster at 01:00 with 30 min levels.
  REQUIRE(m.isochrones.departures.size() == 1);
  CHECK(m.isochrones.departures[0] == t0 + 3600);
  CHECK(m.isochrones.levels_s.at(1) == 1800);
  const std::size_t far = g.index(0, 0);
  CHECK(std::fabs(m.isochrones.value_s[far] - exact_V(0, 0, 1.0)) < 0.01 * exact_V(0, 0, 1.0));

  // Rendezvous: one pair per follower, leader arrival from the exact V.
  REQUIRE(m.rendezvous.size() == 2);
  const RendezvousPair& same = m.rendezvous[0];
  CHECK(same.plan == "same-time");
  CHECK(same.follower == "auv-2");
  CHECK_FALSE(same.free_departure);
  const double V1 = exact_V(1000, 2500, 1.0);
  CHECK(std::fabs(same.maps.leader_arrival - (t0 + 1800 + V1)) < 0.01 * V1);
  CHECK(same.maps.band_s == 600);
  for (std::size_t p = 0; p < g.size(); p += 37) {
    const double x = g.x(int(p % g.nx)), y = g.y(int(p / g.nx));
    const double d = exact_V(x, y, 1.0) - V1;
    if (std::fabs(std::fabs(d) - 600) < 0.02 * (V1 + exact_V(x, y, 1.0))) continue;  // too close to call
    CHECK(same.maps.band[p] == (std::fabs(d) <= 600 ? 1 : 0));
  }
  const RendezvousPair& free = m.rendezvous[1];
  CHECK(free.free_departure);
  CHECK(free.follower_speed_mps == Approx(0.7));
  // The slow vehicle near the leader's line cannot leave early enough from far away, but a
  // steady current makes t + V linear in t: where it matches, the residual is 0 and
  // t_r = A1 - V.
  const double A1 = t0 + exact_V(1000, 1000, 1.0);
  int matched = 0;
  for (std::size_t p = 0; p < g.size(); p += 13) {
    const double x = g.x(int(p % g.nx)), y = g.y(int(p / g.nx));
    const double V = exact_V(x, y, 0.7);
    if (!std::isfinite(V) || kTarget.distance_to_centre(x, y) < 1000) continue;
    const double tr = A1 - V;
    if (tr < t0 + 60 || tr > t0 + 3 * 3600 - 60) continue;
    CHECK(std::fabs(free.maps.free_departure[p] - tr) <= 0.015 * (V + A1 - t0));
    CHECK(free.maps.free_residual_s[p] == 0);
    CHECK(free.maps.free_feasible[p] == 1);
    ++matched;
  }
  CHECK(matched > 20);

  // The best deployment: the reachable cell of least time to target outside the disc, and its
  // own optimal path first among the trajectories.
  REQUIRE(m.best);
  double least = INFINITY;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const double v = time_to_target[g.index(i, j)];
      if (std::isfinite(v) && !kTarget.contains(g.x(i), g.y(j))) least = std::min(least, v);
    }
  CHECK(m.best->time_to_target_s == Approx(least));
  CHECK(time_to_target[g.index(m.best->i, m.best->j)] == Approx(least));
  CHECK(m.best->departure == deploy_time[g.index(m.best->i, m.best->j)]);

  // Trajectories: the best deployment's, then a leader per plan and the followers with a start.
  REQUIRE(m.trajectories.size() == 5);
  CHECK(m.trajectories[0].name == "deployment/" + m.vehicle_name);
  CHECK(m.trajectories[0].path.departure == m.best->departure);
  CHECK(m.trajectories[0].path.points.front().x_m == Approx(m.best->x_m));
  CHECK(m.trajectories[1].name == "same-time/leader");
  CHECK(m.trajectories[2].name == "same-time/auv-2");
  CHECK(m.trajectories[4].name == "free-time/slow");
  for (const NamedTrajectory& t : m.trajectories) {
    INFO(t.name << ": travel " << t.path.travel_time_s() << " s, V " << t.path.expected_time_s << " s");
    REQUIRE(t.path.status == TrajectoryStatus::reached);
    // The best deployment lies next to the disc: a path of a few points.
    REQUIRE(t.path.points.size() > (t.plan_index < 0 ? 1u : 10u));
    // Against the solver's V and against the exact least time (the path is the more accurate).
    CHECK(std::fabs(t.path.travel_time_s() - t.path.expected_time_s) < 0.015 * t.path.expected_time_s + 1.0);
    const double exact = exact_V(t.path.points.front().x_m, t.path.points.front().y_m, t.speed_mps);
    CHECK(std::fabs(t.path.travel_time_s() - exact) < 0.01 * exact + 1.0);
    CHECK(kTarget.distance_to_centre(t.path.points.back().x_m, t.path.points.back().y_m) ==
          Approx(kTarget.radius_m).margin(1.0));
  }
  const NamedTrajectory& slow = m.trajectories[4];
  CHECK(std::fabs(slow.mismatch_s) < 0.01 * slow.path.expected_time_s);
  CHECK(std::fabs(m.trajectories[2].mismatch_s -
                  (exact_V(2500, 4000, 1.0) - V1)) < 0.01 * V1);
}

TEST_CASE("derive refuses an isochrone departure outside the window, naming the key, and writes nothing") {
  const fs::path work = prepare("derive-bad");
  test::write_text(work / "s.yaml",
                   scenario_text(work, "") + "");
  std::string text = test::read_text(work / "s.yaml");
  text.replace(text.find("[2020-01-01T01:00Z]"), 19, "[2020-01-02T01:00Z]");
  test::write_text(work / "s.yaml", text);
  const auto run = test::run_stage_exe("tideplan-derive", "--scenario " + (work / "s.yaml").string());
  CHECK(run.status == 2);
  CHECK(run.output.find("deployment.isochrone_departures[0]") != std::string::npos);
  CHECK_FALSE(fs::exists(work / "maps.nc"));
}
