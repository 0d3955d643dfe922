// Bad `ensemble:` keys and `deployment.robust` are refused by the ensemble stage with exit 2
// and one line naming the key, before anything is written (docs/ensembles.md).
#include <catch2/catch.hpp>

#include <algorithm>

#include "tests/support/fixtures.hpp"
#include "tests/support/hostile_paths.hpp"
#include "tests/support/tiny_scenario.hpp"

namespace fs = std::filesystem;
using namespace tideplan::test;

TEST_CASE("bad ensemble keys are refused with exit 2 and one line naming the key", "[ensemble]") {
  struct Case {
    std::string yaml, says;
  };
  const std::vector<Case> cases{
      {"ensemble:\n  members: -1\n", "key 'ensemble.members': expected a count of members from 0 to 1000"},
      {"ensemble:\n  members: 2.5\n", "key 'ensemble.members'"},
      {"ensemble:\n  members: 4\n  files: [a.nc]\n", "key 'ensemble.members': expected 0 when ensemble.files"},
      {"ensemble:\n  members: 4\n  phase_sd: 5h\n", "key 'ensemble.phase_sd': expected a tidal phase error of at most 3h"},
      {"ensemble:\n  members: 4\n  amplitude_sd: -0.1\n", "key 'ensemble.amplitude_sd'"},
      {"ensemble:\n  members: 4\n  wind_drift_sd_mps: 3\n", "key 'ensemble.wind_drift_sd_mps'"},
      {"ensemble:\n  members: 4\n  deadline: tomorrow\n", "key 'ensemble.deadline'"},
      {"ensemble:\n  member: 4\n", "ensemble.member"},
      {"deployment:\n  robust: median\n", "key 'deployment.robust'"},
      {"ensemble:\n  files: [does-not-exist-*.nc]\n", "does-not-exist-*.nc"},
  };
  for (const Case& c : cases) {
    const TinyScenario s = make_tiny_scenario("ensemble-refused", c.yaml);
    const StageRun r = run_stage_exe("tideplan-ensemble", "--scenario " + s.yaml.string());
    INFO(c.yaml << "=> " << r.output);
    CHECK(r.status == 2);
    CHECK_THAT(r.output, Catch::Contains(c.says));
    CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);
    CHECK_FALSE(fs::exists(s.work / "members"));
  }
}

TEST_CASE("without an ensemble the stage has nothing to do", "[ensemble]") {
  const TinyScenario s = make_tiny_scenario("ensemble-none");
  const StageRun io = run_stage_exe("tideplan-ensemble", "--scenario " + s.yaml.string() + " --print-io");
  INFO(io.output);
  REQUIRE(io.status == 0);
  CHECK(io.output.find("\nout ") == std::string::npos);
  const StageRun r = run_stage_exe("tideplan-ensemble", "--scenario " + s.yaml.string());
  REQUIRE(r.status == 0);
  CHECK_FALSE(fs::exists(s.work / "members"));
}

TEST_CASE("MPI_RANKS that is not a count of ranks is refused by the runner in one line", "[ensemble]") {
  const TinyScenario s = make_tiny_scenario("ensemble-ranks");
  for (const char* ranks : {"0", "two", "-1", "99999"}) {
    const ProgramRun r = run_in(s.folder, {"BIN=" TIDEPLAN_BIN_DIR, std::string("MPI_RANKS=") + ranks, kRunScenarioScript,
                                           s.yaml.string()});
    INFO(ranks << " => " << r.output);
    CHECK(r.status == 2);
    CHECK_THAT(r.output, Catch::Contains(std::string("MPI_RANKS=") + ranks + ": expected a number of MPI ranks"));
    CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);
  }
}
