// Unattended runs (scripts/run-scenario, docs/operations.md): a published set with its
// manifest, stage caching across runs, a run killed during the solve leaving the last good
// products intact, and a second concurrent run refused with exit status 75.
#include <catch2/catch.hpp>

#include <signal.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/artefacts/value_artefact.hpp"
#include "tests/support/background_run.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/tiny_scenario.hpp"

namespace fs = std::filesystem;
using namespace tideplan;
using namespace tideplan::test;

namespace {

const std::string kRunScenario = std::string(TIDEPLAN_SOURCE_DIR) + "/scripts/run-scenario";

std::vector<std::string> run_args(const TinyScenario& s) {
  // The chain starts at the solve: flow.nc is the test's own.
  return {"/usr/bin/env", "BIN=" TIDEPLAN_BIN_DIR, kRunScenario, "--from", "solve", s.yaml.string()};
}

int run_to_end(const TinyScenario& s, std::string* output = nullptr) {
  BackgroundRun run(run_args(s));
  const int status = run.wait_exit();
  if (output) *output = run.output();
  if (status != 0) UNSCOPED_INFO(run.output());
  return status;
}

std::string file_bytes(const fs::path& p) { return read_text(p); }

// The scenario changed (a slower vehicle), so that every stage from the solve on reruns.
void slow_down(const TinyScenario& s) {
  std::string yaml = read_text(s.yaml);
  const auto at = yaml.find("speed_mps: 1.0");
  REQUIRE(at != std::string::npos);
  yaml.replace(at, 14, "speed_mps: 0.8");
  write_text(s.yaml, yaml);
}

const std::string kQuiet = "export:\n  figures: false\n  report: false\n";

}  // namespace

TEST_CASE("a run publishes the products as a set with run.json, and a rerun keeps up-to-date stages") {
  const TinyScenario s = make_tiny_scenario("unattended-publish", kQuiet);
  std::string out;
  REQUIRE(run_to_end(s, &out) == 0);
  REQUIRE(fs::is_symlink(s.work));  // the published set
  REQUIRE(fs::exists(s.work / "value.nc"));
  REQUIRE(fs::exists(s.work / "flow.nc"));
  REQUIRE(out.find("solve") != std::string::npos);
  const std::string manifest = read_text(s.work / "run.json");
  // The solve ran and was measured; flow.nc (no stage of this run wrote it) is an input.
  CHECK(manifest.find("\"stage\": \"solve\",\n      \"status\": \"ran\"") != std::string::npos);
  CHECK(manifest.find("\"peak_memory_mib\"") != std::string::npos);
  CHECK(manifest.find("\"path\": \"flow.nc\"") != std::string::npos);
  CHECK(manifest.find("\"path\": \"value.nc\"") != std::string::npos);
  CHECK(manifest.find("\"sha256\"") != std::string::npos);
  const auto first_time = fs::last_write_time(s.work / "value.nc");
  const fs::path first_set = fs::read_symlink(s.work);

  REQUIRE(run_to_end(s, &out) == 0);
  CHECK(fs::read_symlink(s.work) != first_set);
  CHECK(fs::last_write_time(s.work / "value.nc") == first_time);
  const std::string again = read_text(s.work / "run.json");
  CHECK(again.find("\"status\": \"up-to-date\"") != std::string::npos);
  // The up-to-date solve keeps the time and memory of the run that made value.nc.
  const std::size_t solve = again.find("\"stage\": \"solve\"");
  REQUIRE(solve != std::string::npos);
  const std::string record = again.substr(solve, again.find('}', solve) - solve);
  CHECK(record.find("\"wall_s\"") != std::string::npos);
  CHECK(record.find("\"peak_memory_mib\"") != std::string::npos);
  CHECK(record.find("\"produced_by\": \"" + first_set.filename().string()) != std::string::npos);
  CHECK(!fs::exists(s.work / ".previous-run.json"));
  CHECK(out.find("up to date") != std::string::npos);
  CHECK(fs::exists(s.work / "run.log"));
}

TEST_CASE("a run killed during the solve leaves the previous products intact and readable") {
  const TinyScenario s = make_tiny_scenario("unattended-kill", kQuiet, "2h", 4);
  REQUIRE(run_to_end(s) == 0);
  const std::string value_before = file_bytes(s.work / "value.nc");
  const std::string manifest_before = read_text(s.work / "run.json");
  const fs::path set_before = fs::read_symlink(s.work);
  const double speed_before = read_values(s.work / "value.nc").by_speed[0].speed_mps;

  slow_down(s);
  for (int sig : {SIGKILL, SIGTERM}) {
    BackgroundRun run(run_args(s));
    REQUIRE(run.wait_for("running solve", 20));
    REQUIRE(run.wait_for("solve 0.80 m/s: 10 %", 20));  // the solver is computing
    run.signal_group(sig);
    const int status = run.wait_exit();
    INFO(run.output());
    CHECK(status != 0);
    if (sig == SIGTERM) CHECK(run.output().find("last good products") != std::string::npos);
    CHECK(fs::read_symlink(s.work) == set_before);
    CHECK(file_bytes(s.work / "value.nc") == value_before);
    CHECK(read_text(s.work / "run.json") == manifest_before);
    CHECK(read_values(s.work / "value.nc").by_speed[0].speed_mps == speed_before);
  }
  // The next run completes, publishes the new solve and clears the killed run's staging.
  REQUIRE(run_to_end(s) == 0);
  CHECK(read_values(s.work / "value.nc").by_speed[0].speed_mps == Approx(0.8));
  int sets = 0;
  for (const auto& e : fs::directory_iterator(s.work.parent_path() / "tiny.runs"))
    sets += e.path().filename().string().rfind("run-", 0) == 0;
  CHECK(sets == 2);  // the new set and the previous one, nothing of the killed runs
}

TEST_CASE("a second run of the same scenario while one is running is refused with exit 75") {
  const TinyScenario s = make_tiny_scenario("unattended-lock", kQuiet, "2h", 4);
  BackgroundRun first(run_args(s));
  REQUIRE(first.wait_for("running solve", 20));
  BackgroundRun second(run_args(s));
  const int refused = second.wait_exit();
  INFO(second.output());
  CHECK(refused == 75);
  CHECK(second.output().find("holds") != std::string::npos);
  CHECK(std::count(second.output().begin(), second.output().end(), '\n') == 1);  // one line
  CHECK(first.wait_exit() == 0);
  CHECK(fs::exists(s.work / "value.nc"));
}
