// A scenario's `mission:` through the stages (docs/missions.md): solve writes each stage's V
// and the greedy legs into value.nc, derive plans the mission into maps.nc, export writes its
// GeoPackage layers, waypoints, export.json section and figures. On the tiny scenario's
// uniform steady current each leg has an exact time, so the planned total must be the exact
// legs plus the surveys; with a recovery window the mission ends inside it or V says it
// cannot. Bad mission keys are refused with exit 2 and one line naming the key.
#include <catch2/catch.hpp>

#include <ogrsf_frmts.h>

#include <cmath>

#include "core/solver/value_solver.hpp"
#include "io/artefacts/maps_artefact.hpp"
#include "io/artefacts/value_artefact.hpp"
#include "planners/mission_plan.hpp"
#include "tests/support/exported_scenario.hpp"
#include "tests/support/gdal_datasets.hpp"
#include "tests/support/hostile_paths.hpp"
#include "tests/support/mission_stops.hpp"
#include "tests/support/scenario_errors.hpp"

namespace fs = std::filesystem;
using namespace tideplan;
using namespace tideplan::test;

namespace {

// Launch, two sites and the recovery area (the tiny scenario's target) in metres.
constexpr double kLaunchX = 481500, kLaunchY = 4250400;
constexpr double kEastX = 483800, kEastY = 4250600, kNorthX = 483800, kNorthY = 4252600;
constexpr double kEastSurvey = 1200, kNorthSurvey = 600;

std::string mission_yaml(const std::string& more = "") {
  return "mission:\n"
         "  launch: {x_m: 481500, y_m: 4250400}\n"
         "  sites:\n"
         "    - {name: east, x_m: 483800, y_m: 4250600, radius_m: 150, survey: 20min}\n"
         "    - {name: north, x_m: 483800, y_m: 4252600, radius_m: 150, survey: 10min}\n" +
         more;
}

// The exact least time of one leg from a point to a disc in the tiny scenario's current.
double exact_leg(const TinyScenario& s, double x0, double y0, double cx, double cy, double R) {
  return arrival_time_uniform(cx - x0, cy - y0, s.u_mps, s.v_mps, 1.0, R);
}

}  // namespace

TEST_CASE("a two-site mission in a uniform steady current: the plan's total is the exact legs plus the surveys") {
  const TinyScenario s = exported_scenario("mission-exact", mission_yaml() + "export:\n  figures: true\n");
  const double T1 = exact_leg(s, kLaunchX, kLaunchY, kEastX, kEastY, 150);
  const double T2 = exact_leg(s, kEastX, kEastY, kNorthX, kNorthY, 150);
  const double T3 = exact_leg(s, kNorthX, kNorthY, s.target_x_m, s.target_y_m, s.target_radius_m);
  const double exact = T1 + T2 + T3 + kEastSurvey + kNorthSurvey;

  // value.nc: one V per stage every 5 min (the 20 min launch step over the solver's 4 internal
  // steps), the first over the launch window, the others to the horizon.
  const ValueArtefact values = read_values(s.work / "value.nc");
  REQUIRE(values.mission_stages.size() == 3);
  REQUIRE(values.greedy_legs.size() == 2);
  const std::vector<UtcSeconds>& launch = values.by_speed.front().departures;
  const std::vector<UtcSeconds>& first = values.mission_stages.front().departures;
  CHECK(first.size() == 13);
  CHECK(first.front() == launch.front());
  CHECK(first.back() == Approx(launch.back()));
  CHECK(values.mission_stages.back().departures.size() == 37);
  CHECK(values.mission_stages.back().departures.back() == Approx(values.by_speed.front().horizon_end));

  const MapsArtefact maps = read_maps(s.work / "maps.nc");
  REQUIRE(maps.mission);
  REQUIRE(maps.mission->schedules.size() == 2);
  const MissionSchedule& opt = *maps.mission->schedule("optimal");
  const MissionSchedule& greedy = *maps.mission->schedule("greedy");
  INFO("exact legs " << T1 << " + " << T2 << " + " << T3 << " s, total " << exact << " s; planned "
                     << opt.total_s() << " s (V " << opt.expected_s << " s), greedy " << greedy.total_s() << " s");
  REQUIRE(opt.status == TrajectoryStatus::reached);
  REQUIRE(greedy.status == TrajectoryStatus::reached);
  CHECK(opt.launch_x_m == kLaunchX);
  CHECK(opt.total_s() == Approx(exact).epsilon(0.005));
  CHECK(opt.expected_s == Approx(exact).epsilon(0.005));
  // Steady current, no windows: flying each leg as fast as possible is optimal too.
  CHECK(greedy.total_s() == Approx(opt.total_s()).epsilon(0.002));
  const MissionStop& east = mission_stop(opt, "east");
  CHECK(east.arrival - opt.launch == Approx(T1).epsilon(0.01));
  CHECK(east.wait_s() == Approx(0).margin(1e-6));
  CHECK(east.survey_end - east.survey_start == Approx(kEastSurvey));
  CHECK(mission_stop(opt, "north").arrival - east.survey_end == Approx(T2).epsilon(0.01));
  CHECK(mission_stop(opt, "recovery").arrival == Approx(opt.end));
  // Steady: every launch layer gives the same total, so t* is the first (ties to the earliest).
  CHECK(opt.launch == Approx(values.mission_stages.front().departures.front()));
  REQUIRE(!maps.mission->by_launch_time.empty());
  for (const LaunchComparison& c : maps.mission->by_launch_time)
    if (!std::isnan(c.optimal_s)) CHECK(c.optimal_s == Approx(exact).epsilon(0.005));

  // The maps: total mission time at the launch's cell is V there, the best launch time a time.
  const MapLayer* total = maps.layer("mission_time");
  REQUIRE(total);
  REQUIRE(maps.layer("mission_launch_time"));
  const int i = static_cast<int>(std::lround(maps.grid.fi(kLaunchX))), j = static_cast<int>(std::lround(maps.grid.fj(kLaunchY)));
  CHECK(total->values[maps.grid.index(i, j)] == Approx(exact).epsilon(0.01));

  // The legs as trajectories, one per stop and schedule, each from the previous stop.
  std::size_t legs = 0;
  for (const NamedTrajectory& t : maps.trajectories) legs += t.name.rfind("mission/", 0) == 0;
  CHECK(legs == 3);

  // Exports: the GeoPackage's mission layers, the whole mission's waypoints, export.json, figures.
  Dataset gpkg = open_vectors(s.work / "tideplan.gpkg");
  OGRLayer* sites = gpkg->GetLayerByName("mission_sites");
  OGRLayer* stops = gpkg->GetLayerByName("mission_stops");
  REQUIRE(sites);
  REQUIRE(stops);
  CHECK(sites->GetFeatureCount() == 3);
  CHECK(stops->GetFeatureCount() == 6);
  stops->SetAttributeFilter("schedule = 'optimal' AND stop = 'east'");
  OGRFeature* f = stops->GetNextFeature();
  REQUIRE(f);
  CHECK(std::string(f->GetFieldAsString("survey_start_iso")) == format_iso8601(east.survey_start));
  CHECK(f->GetFieldAsInteger("window_met") == 1);
  OGRFeature::DestroyFeature(f);
  const std::string waypoints = read_text(s.work / "waypoints" / "mission_auv-1.csv");
  CHECK(std::count(waypoints.begin(), waypoints.end(), '\n') > 10);
  const std::string summary = read_text(s.work / "export.json");
  CHECK(summary.find("\"mission\": {\"schedules\"") != std::string::npos);
  for (const char* png : {"mission_timeline.png", "mission_comparison.png", "mission_time.png"}) {
    INFO(png);
    Dataset d = open_raster(s.work / "figures" / png);
    CHECK(d->GetRasterXSize() > 800);
  }
}

TEST_CASE("a recovery window: every launch either ends inside it or V says the mission cannot be done") {
  // Flown at once the mission ends about 2 h 5 min after launch; recovery only 2 h 30 to 2 h 50
  // after the window start. An early arrival waits at the recovery area.
  const TinyScenario s = exported_scenario(
      "mission-window", mission_yaml("  recovery_between: [\"2018-09-13T02:30Z\", \"2018-09-13T02:50Z\"]\n") +
                            "export:\n  figures: false\n");
  const UtcSeconds open = *parse_iso8601("2018-09-13T02:30Z"), close = *parse_iso8601("2018-09-13T02:50Z");
  const ValueArtefact values = read_values(s.work / "value.nc");
  const FlowField flow = read_flow(s.work / "flow.nc");
  REQUIRE(values.mission_stages.size() == 3);
  Mission m;
  m.sites.push_back({{kEastX, kEastY, 150}, kEastSurvey, false, {}});
  m.sites.push_back({{kNorthX, kNorthY, 150}, kNorthSurvey, false, {}});
  m.recovery = values.target;
  m.recovery_window = {open, close};
  const std::vector<ValueSampler> stages(values.mission_stages.begin(), values.mission_stages.end());
  const CurrentSampler current(flow);
  int inside = 0, impossible = 0;
  for (const UtcSeconds t : values.mission_stages.front().departures) {
    const auto V = stages.front().value(t, kLaunchX, kLaunchY);
    const MissionPlan p = plan_mission(stages, m, current, t, kLaunchX, kLaunchY);
    INFO("launch " << format_iso8601(t) << ": V " << (V ? *V : -1) << " s, plan " << to_string(p.status) << " ends "
                   << format_iso8601(p.end));
    if (!V) {
      ++impossible;
      continue;
    }
    REQUIRE(p.status == TrajectoryStatus::reached);
    CHECK(p.end >= open - 1e-6);
    CHECK(p.end <= close + 1e-6);
    CHECK(p.total_s() == Approx(*V).epsilon(0.01));
    ++inside;
  }
  CHECK(inside >= 2);
  // What the maps and the report take: the best launch waits least, and ends in the window.
  const MapsArtefact maps = read_maps(s.work / "maps.nc");
  REQUIRE(maps.mission);
  const MissionSchedule& opt = *maps.mission->schedule("optimal");
  REQUIRE(opt.status == TrajectoryStatus::reached);
  CHECK(opt.end >= open - 1e-6);
  CHECK(opt.end <= close + 1e-6);
  CHECK(mission_stop(opt, "recovery").window_met());
  for (const LaunchComparison& c : maps.mission->by_launch_time)
    if (!std::isnan(c.optimal_s)) CHECK(c.optimal_s >= opt.total_s() - 1.0);
}

TEST_CASE("bad mission keys are refused with exit 2 and one line naming the key") {
  auto solve = [](const std::string& mission) {
    const TinyScenario s = make_tiny_scenario("mission-refused", mission);
    const StageRun r = run_stage_exe("tideplan-solve", "--scenario " + s.yaml.string());
    return std::pair{r, fs::exists(s.work / "value.nc")};
  };
  struct Case {
    std::string yaml, says;
  };
  const std::vector<Case> cases{
      {mission_yaml("  recovery_window: [\"2018-09-13T02:30Z\", \"2018-09-13T02:50Z\"]\n"), "key 'mission.recovery_window'"},
      {"mission:\n  sites:\n    - {name: a, x_m: 483800, y_m: 4250600, radius_m: 150, survey: 20min, wait: true}\n",
       "unknown key 'mission.sites[0].wait'"},
      {"mission:\n  sites:\n    - {name: a, x_m: 483800, y_m: 4250600, radius_m: 150}\n", "key 'mission.sites[0].survey'"},
      {"mission:\n  sites:\n    - {name: a, x_m: 483800, y_m: 4250600, survey: 1h}\n", "key 'mission.sites[0].radius_m'"},
      {"mission:\n  sites:\n    - {name: a, x_m: 483800, y_m: 4250600, radius_m: 150, survey: 1h}\n"
       "    - {name: a, x_m: 483800, y_m: 4252600, radius_m: 150, survey: 1h}\n",
       "key 'mission.sites[1].name': expected a name no other site has"},
      {mission_yaml("  recovery_between: [\"2018-09-13T02:50Z\", \"2018-09-13T02:30Z\"]\n"),
       "key 'mission.recovery_between[1]': expected a time after 2018-09-13T02:50Z"},
      // Known only against the forecast: on land, smaller than a cell, outside the horizon.
      {"mission:\n  sites:\n    - {name: a, x_m: 480500, y_m: 4252800, radius_m: 150, survey: 20min}\n",
       "key 'mission.sites[0]': the centre lies on an obstacle"},
      {"mission:\n  sites:\n    - {name: a, x_m: 483800, y_m: 4250600, radius_m: 50, survey: 20min}\n",
       "key 'mission.sites[0].radius_m': expected a radius of at least one grid cell (100 m)"},
      {mission_yaml("  recovery_between: [\"2018-09-13T02:30Z\", \"2018-09-13T05:00Z\"]\n"),
       "key 'mission.recovery_between': expected times from the departure window's start"},
      {"mission:\n  sites:\n    - {name: a, x_m: 483800, y_m: 4250600, radius_m: 150, survey: 20min,"
       " arrive_between: [\"2018-09-12T23:00Z\", \"2018-09-13T01:00Z\"]}\n",
       "key 'mission.sites[0].arrive_between': expected times from the departure window's start"},
  };
  for (const Case& c : cases) {
    const auto [r, wrote] = solve(c.yaml);
    INFO(c.yaml << "=> " << r.output);
    CHECK(r.status == 2);
    CHECK_THAT(r.output, Catch::Contains(c.says));
    CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);
    CHECK_FALSE(wrote);
  }
}
