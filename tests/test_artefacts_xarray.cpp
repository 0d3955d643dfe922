// The NetCDF artefacts of sado-small (forecast.nc, flow.nc, value.nc, maps.nc) opened as a
// scientist would, with xarray (tests/artefacts/check_xarray.py): times decode to UTC
// datetimes, data variables carry units or flag meanings, the CRS has a CF grid mapping, no
// coordinate has a fill value, and no unreachable value of V decodes as a number.
#include <catch2/catch.hpp>

#include <cstdlib>

#include "tests/support/exported_scenario.hpp"
#include "tests/support/fixtures.hpp"

TEST_CASE("every NetCDF artefact reads cleanly in xarray: times, units, flags, grid mapping, unreachable V") {
  const auto work = tideplan::test::temp_dir("xarray");
  const std::string common = "--scenario " TIDEPLAN_SOURCE_DIR "/scenarios/sado-small.yaml --work-dir " + work.string();
  for (const std::string stage : {"synth-forecast", "ingest", "regrid", "solve", "derive"}) {
    std::string args = common;
    if (stage == "ingest") args += " --forecast " + (work / "synthetic" / "sado-map.nc").string();
    const auto run = tideplan::test::run_stage_exe("tideplan-" + stage, args);
    INFO(stage << ": " << run.output);
    REQUIRE(run.status == 0);
  }
  std::string cmd = "/usr/bin/python3 " TIDEPLAN_SOURCE_DIR "/tests/artefacts/check_xarray.py";
  for (const char* f : {"forecast.nc", "flow.nc", "value.nc", "maps.nc"}) cmd.append(" ").append((work / f).string());
  INFO(cmd);
  CHECK(std::system((cmd + " 2>&1").c_str()) == 0);
}

TEST_CASE("maps.nc with rendezvous maps and several trajectories reads cleanly in xarray") {
  const tideplan::test::TinyScenario& s = tideplan::test::exported_tiny_scenario();
  std::string cmd = "/usr/bin/python3 " TIDEPLAN_SOURCE_DIR "/tests/artefacts/check_xarray.py";
  for (const char* f : {"flow.nc", "value.nc", "maps.nc"}) cmd.append(" ").append((s.work / f).string());
  INFO(cmd);
  CHECK(std::system((cmd + " 2>&1").c_str()) == 0);
}
