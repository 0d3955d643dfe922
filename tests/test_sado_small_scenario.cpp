// scenarios/sado-small.yaml end to end: the synthetic forecast, ingest, regrid, solve (and
// derive when built) into a temporary work_dir; the window starts at the low water found at
// Setubal, within 10 minutes of 2018-09-13T23:27Z.
#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>

#include "core/clock.hpp"
#include "io/artefacts/flow_artefact.hpp"
#include "io/artefacts/maps_artefact.hpp"
#include "io/artefacts/value_artefact.hpp"
#include "tests/support/error_stats.hpp"
#include "tests/support/fixtures.hpp"

using namespace tideplan;

TEST_CASE("sado-small runs end to end on the synthetic forecast in under a minute") {
  const auto work = test::temp_dir("sado-small");
  const std::string scenario = std::string(TIDEPLAN_SOURCE_DIR) + "/scenarios/sado-small.yaml";
  const std::string common = "--scenario " + scenario + " --work-dir " + work.string();
  const auto start = std::chrono::steady_clock::now();
  for (const std::string stage : {"synth-forecast", "ingest", "regrid", "solve", "derive"}) {
    if (!std::filesystem::exists(std::string(TIDEPLAN_BIN_DIR) + "/tideplan-" + stage)) continue;
    // forecast.path follows work_dir only as loaded from the file, so name the generated file.
    const std::string extra = stage == "ingest" ? " --forecast " + (work / "synthetic" / "sado-map.nc").string() : "";
    const auto run = test::run_stage_exe("tideplan-" + stage, common + extra);
    INFO(stage << ": " << run.output);
    REQUIRE(run.status == 0);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  INFO("chain took " << seconds << " s");
  CHECK(seconds < 60);
  REQUIRE(std::filesystem::exists(work / "value.nc"));
  const auto window_start = read_flow_window_start(work / "flow.nc");
  REQUIRE(window_start.has_value());
  INFO("window starts " << format_iso8601(*window_start));
  REQUIRE(std::fabs(*window_start - *parse_iso8601("2018-09-13T23:27Z")) <= 600);

  // What physics allows, at every node and layer of the real job: no vehicle reaches the
  // disc sooner than its distance over r + max|v|, V is 0 inside it, and no optimal path
  // gains more average speed from the current than max|v| / r.
  const double vmax = read_flow(work / "flow.nc").max_speed_mps();
  const ValueArtefact values = read_values(work / "value.nc");
  for (const ValueFunction& V : values.by_speed) {
    const test::BoundCheck b = test::check_lower_bound(V, values.target, vmax);
    INFO(V.speed_mps << " m/s, max |v| " << vmax << " m/s: " << b.str());
    CHECK(b.checked > 1000);
    CHECK(b.below_bound == 0);
    CHECK(b.nonzero_in_target == 0);
  }
  if (std::filesystem::exists(work / "maps.nc")) {
    const MapsArtefact maps = read_maps(work / "maps.nc");
    double highest = -INFINITY;
    REQUIRE(maps.layer("velocity_gain"));
    for (const double g : maps.layer("velocity_gain")->values)
      if (std::isfinite(g)) highest = std::max(highest, double(g));
    INFO("velocity gain up to " << highest << ", max |v| / r = " << vmax / maps.speed_mps);
    CHECK(highest <= vmax / maps.speed_mps);
  }
}
