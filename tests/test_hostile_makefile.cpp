// `make scenario=NAME [FORECAST=...]` (Makefile): the scenario must be a plain name, checked
// before anything is installed or built; neither value is ever expanded by make or parsed by
// a shell (a `$(shell ...)` or a `; touch` in them stays text), and the runner's own exit
// status is named on make's last line (GNU make itself can only exit 2 when a recipe fails).
// The Makefile and scripts run from a copy in a test folder, with this build's stages.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>

#include "tests/support/hostile_paths.hpp"

namespace fs = std::filesystem;
using namespace tideplan;
using namespace tideplan::test;

namespace {

// A copy of the Makefile and scripts/ with scenarios/tiny.yaml, the tiny scenario.
TinyScenario make_sandbox(const std::string& name) {
  const fs::path dir = temp_dir(name);
  const fs::path src = TIDEPLAN_SOURCE_DIR;
  fs::copy_file(src / "Makefile", dir / "Makefile");
  fs::copy(src / "scripts", dir / "scripts", fs::copy_options::recursive);
  return tiny_scenario_at(name + "-model", dir / "out" / "tiny", dir / "scenarios" / "tiny.yaml",
                          "export:\n  figures: false\n  report: false\n");
}

ProgramRun make_in(const fs::path& dir, std::vector<std::string> vars) {
  std::vector<std::string> argv{"BIN=" TIDEPLAN_BIN_DIR, "/usr/bin/make", "--no-print-directory",
                                "BUILD=" + fs::path(TIDEPLAN_BIN_DIR).parent_path().string()};
  argv.insert(argv.end(), vars.begin(), vars.end());
  return run_in(dir, argv);
}

}  // namespace

TEST_CASE("make refuses a scenario that is not a plain name, before building, and runs nothing from it") {
  const TinyScenario s = make_sandbox("hostile-make-name");
  const fs::path dir = s.yaml.parent_path().parent_path();
  for (const std::string& bad : {std::string("tiny small"), "tiny; touch " + (dir / "PWN1").string(),
                                 "$(shell touch " + (dir / "PWN2").string() + ")", std::string("../tiny"),
                                 std::string(".tiny"), "tiny`touch " + (dir / "PWN3").string() + "`"}) {
    const ProgramRun r = make_in(dir, {"scenario=" + bad});
    INFO(bad << ": " << r.output);
    CHECK(r.status == 2);
    CHECK_THAT(r.output, Catch::Contains("make: scenario=") &&
                             Catch::Contains("expected the name of a scenarios/NAME.yaml"));
    CHECK_FALSE(fs::exists(dir / "out" / "tiny.lock"));  // the runner never started
  }
  CHECK(files_named(dir, "PWN").empty());
}

TEST_CASE("FORECAST given to make reaches the stages as text, never expanded") {
  const TinyScenario s = make_sandbox("hostile-make-forecast");
  const fs::path dir = s.yaml.parent_path().parent_path();
  const std::string forecast = (dir / "none").string() + "/$(shell touch " + (dir / "PWN4").string() + ")/*.nc";
  ProgramRun r = make_in(dir, {"scenario=tiny", "FORECAST=" + forecast});
  INFO(r.output);
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains("no file matches '" + forecast + "'"));
  CHECK_THAT(r.output, Catch::Contains("make: scripts/run-scenario tiny exited with status 2"));
  // From the environment, likewise.
  r = run_in(dir, {"FORECAST=" + forecast, "BIN=" TIDEPLAN_BIN_DIR, "/usr/bin/make", "--no-print-directory",
                   "BUILD=" + fs::path(TIDEPLAN_BIN_DIR).parent_path().string(), "scenario=tiny"});
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains("no file matches '" + forecast + "'"));
  CHECK(files_named(dir, "PWN").empty());
}

TEST_CASE("make names the runner's exit status 75 when another run holds the lock") {
  const TinyScenario s = make_sandbox("hostile-make-locked");
  const fs::path dir = s.yaml.parent_path().parent_path();
  fs::create_directories(dir / "out");
  const int fd = open((dir / "out" / "tiny.lock").c_str(), O_CREAT | O_WRONLY, 0644);
  REQUIRE(fd >= 0);
  REQUIRE(flock(fd, LOCK_EX | LOCK_NB) == 0);
  const ProgramRun r = make_in(dir, {"scenario=tiny"});
  close(fd);
  INFO(r.output);
  CHECK(r.status != 0);
  CHECK_THAT(r.output, Catch::Contains("holds"));
  CHECK_THAT(r.output, Catch::Contains("make: scripts/run-scenario tiny exited with status 75 (another run holds the lock"));
}
