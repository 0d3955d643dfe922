// scenarios/sado-mission.yaml end to end as an operator runs it (scripts/run-scenario: the
// synthetic forecast, every stage, QGIS's checks and the report, read back in Chromium), then the mission's V on the
// real job against a brute force over the times the north-channel survey may start, with the
// single-leg value functions of the greedy legs (solved without any later stage) as the legs.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <optional>
#include <vector>

#include "io/artefacts/maps_artefact.hpp"
#include "io/artefacts/value_artefact.hpp"
#include "planners/value_sampler.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/hostile_paths.hpp"
#include "tests/support/mission_stops.hpp"

namespace fs = std::filesystem;
using namespace tideplan;
using namespace tideplan::test;

namespace {

// scenarios/sado-mission.yaml in `dir`, its data files named by absolute paths, its products
// under dir/out/sado-mission.
fs::path scenario_in(const fs::path& dir) {
  write_text(dir / "sado-mission.yaml",
             "work_dir: " + (dir / "out" / "sado-mission").string() + "\n" + shipped_scenario_text("sado-mission"));
  return dir / "sado-mission.yaml";
}

// The published products of one operator's run (once per test process).
const fs::path& published() {
  static const fs::path out = [] {
    const fs::path dir = temp_dir("sado-mission");
    const ProgramRun r = run_in(dir, {"BIN=" TIDEPLAN_BIN_DIR, kRunScenarioScript, scenario_in(dir).string()});
    INFO(r.output);
    REQUIRE(r.status == 0);
    CHECK(r.output.find("found problems") == std::string::npos);  // QGIS's checks
    return dir / "out" / "sado-mission";
  }();
  return out;
}

UtcSeconds utc(const char* iso) { return *parse_iso8601(iso); }

}  // namespace

// One test case with a section per check, so that one process runs the job once (ctest runs
// each test case in a process of its own, and the job is most of the time).
TEST_CASE("sado-mission: an operator's run, its plan and its V") {
  const fs::path& out = published();
  SECTION("the plan meets every window, never loses to the greedy plan, and the report shows it") {
    const MapsArtefact maps = read_maps(out / "maps.nc");
    REQUIRE(maps.mission);
    const MissionSchedule& opt = *maps.mission->schedule("optimal");
    REQUIRE(maps.mission->schedule("greedy"));
    INFO("launch " << format_iso8601(opt.launch) << ", end " << format_iso8601(opt.end) << ", total " << opt.total_s()
                   << " s, V " << opt.expected_s << " s");
    REQUIRE(opt.status == TrajectoryStatus::reached);
    CHECK(opt.end >= utc("2018-09-14T08:00Z") - 1e-6);
    CHECK(opt.end <= utc("2018-09-14T10:00Z") + 1e-6);
    const MissionStop& south = mission_stop(opt, "south-channel");
    CHECK(south.arrival >= utc("2018-09-14T05:15Z") - 1e-6);
    CHECK(south.arrival <= utc("2018-09-14T06:15Z") + 1e-6);
    CHECK(south.survey_start == Approx(south.arrival));  // may not wait there
    CHECK(std::fabs(opt.total_s() - opt.expected_s) <= 0.01 * opt.expected_s);

    // Every launch time from the launch point: where both complete, the optimal plan is never
    // longer beyond the plans' own accuracy; where only one does, it is the optimal one.
    std::size_t both = 0, only_optimal = 0, only_greedy = 0;
    double most_saved = -INFINITY;
    for (const LaunchComparison& c : maps.mission->by_launch_time) {
      INFO("launch " << format_iso8601(c.launch) << ": optimal " << c.optimal_s << " s, greedy " << c.greedy_s << " s");
      const bool o = !std::isnan(c.optimal_s), g = !std::isnan(c.greedy_s);
      both += o && g, only_optimal += o && !g, only_greedy += g && !o;
      if (o && g) {
        CHECK(c.optimal_s <= c.greedy_s + 0.005 * c.greedy_s);
        most_saved = std::max(most_saved, c.greedy_s - c.optimal_s);
      }
    }
    INFO(both << " launch times both complete (the optimal saves at most " << most_saved << " s), " << only_optimal
              << " only the optimal, " << only_greedy << " only the greedy");
    CHECK(both >= 3);
    CHECK(only_optimal >= 10);
    CHECK(only_greedy == 0);

    // What the operator reads: the plan in the report, the timeline and comparison figures.
    const std::string html = read_text(out / "report.html");
    CHECK(html.find("<h2>Recommendation: mission plan</h2>") != std::string::npos);
    CHECK(html.find("only the optimal plan completes it") != std::string::npos);
    for (const char* png : {"mission_timeline.png", "mission_comparison.png", "qgis_mission.png"})
      CHECK(html.find(std::string("alt='") + png + "'") != std::string::npos);
    CHECK(fs::exists(out / "waypoints" / "mission_lauv-1.csv"));
    // As Chromium lays it out: every figure embedded, no URL, no word broken.
    const std::string check = "/usr/bin/python3 " TIDEPLAN_SOURCE_DIR "/tests/report/check_report.py " + out.string() + " 2>&1";
    INFO(check);
    CHECK(std::system(check.c_str()) == 0);
  }

  SECTION("V of the whole mission equals the best choice of survey start over the single-leg value functions") {
    const ValueArtefact values = read_values(out / "value.nc");
    REQUIRE(values.mission_stages.size() == 3);
    REQUIRE(values.greedy_legs.size() == 2);
    const ValueSampler mission(values.mission_stages.front());
    // The legs: to the north channel and to the south channel (least time, nothing after them),
    // and the recovery stage (least time to the recovery area, arrivals inside its window).
    const ValueSampler to_north(values.greedy_legs[0]), to_south(values.greedy_legs[1]);
    const ValueSampler to_recovery(values.mission_stages.back());
    const MapsArtefact maps = read_maps(out / "maps.nc");
    REQUIRE(maps.mission);
    const MissionStop& north = mission_stop(maps.mission->schedules.front(), "north-channel");
    const MissionStop& south = mission_stop(maps.mission->schedules.front(), "south-channel");
    const UtcSeconds open = utc("2018-09-14T05:15Z"), close = utc("2018-09-14T06:15Z");

    // The end of the mission leaving (x, y) at t0, the survey at the north channel starting at
    // arrival or any later minute (waiting allowed there), the south-channel survey at arrival
    // (no waiting), which must fall inside its window.
    auto brute = [&](UtcSeconds t0, double x, double y) -> std::optional<double> {
      const auto L1 = to_north.value(t0, x, y);
      if (!L1) return std::nullopt;
      std::optional<double> best;
      const UtcSeconds a1 = t0 + *L1, last = values.mission_stages.back().departures.back();
      // From the arrival, then every whole minute after it (an arrival on a whole minute included).
      for (UtcSeconds s = a1; s + north.survey_s <= last; s = std::floor(s / 60) * 60 + 60) {
        const UtcSeconds d1 = s + north.survey_s;
        const auto L2 = to_south.value(d1, north.x_m, north.y_m);
        if (!L2) continue;
        const UtcSeconds a2 = d1 + *L2;
        if (a2 < open || a2 > close) continue;
        const UtcSeconds d2 = a2 + south.survey_s;
        const auto L3 = to_recovery.value(d2, south.x_m, south.y_m);
        if (!L3) continue;
        const double total = d2 + *L3 - t0;
        if (!best || total < *best) best = total;
      }
      return best;
    };

    std::size_t compared = 0, unreachable_both = 0, only_one = 0;
    double sum_rel = 0, worst_s = 0;
    const ValueFunction& first = values.mission_stages.front();
    const std::size_t every_30_min = static_cast<std::size_t>(std::lround(1800 / (first.departures[1] - first.departures[0])));
    // Launches over the whole area, every 2.5 km, where there is water at the window start.
    const PlaneGrid& g = first.grid;
    std::vector<std::pair<int, int>> nodes;
    for (int j = 5; j < g.ny; j += 25)
      for (int i = 5; i < g.nx; i += 25)
        if (values.by_speed.front().reachable(values.by_speed.front().at(0, i, j))) nodes.push_back({i, j});
    CHECK(nodes.size() >= 10);
    for (std::size_t k = 0; k < first.departures.size(); k += every_30_min)
      for (const auto& [i, j] : nodes) {
        const UtcSeconds t0 = first.departures[k];
        const double x = g.x(i), y = g.y(j);
        const float v = first.at(k, i, j);
        const auto want = brute(t0, x, y);
        INFO("launch " << format_iso8601(t0) << " at node (" << i << ", " << j << "): V " << v << " s, brute force "
                       << (want ? *want : -1) << " s");
        if (!want && !first.reachable(v)) {
          ++unreachable_both;
          continue;
        }
        if (!want || !first.reachable(v)) {
          ++only_one;  // at an edge of a window: one of the two makes it by less than a step
          continue;
        }
        sum_rel += std::fabs(v - *want) / *want;
        worst_s = std::max(worst_s, std::fabs(v - *want));
        CHECK(std::fabs(v - *want) <= 600);  // one of the scenario's departure steps
        ++compared;
      }
    INFO(compared << " launches compared, " << unreachable_both << " unreachable in both, " << only_one
                  << " reachable in one only; mean relative difference " << sum_rel / compared << ", worst " << worst_s
                  << " s");
    CHECK(compared >= 40);
    CHECK(unreachable_both >= 20);
    CHECK(only_one <= compared / 10);
    CHECK(sum_rel / compared < 0.005);
  }
}
