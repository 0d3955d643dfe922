// A value quoted into an error (issue 16, item 8) stays one short line: every log record is
// one line of at most 1000 characters, control characters shown as \xNN.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>

#include "tests/support/hostile_paths.hpp"
#include "tests/support/model_fixtures.hpp"
#include "tests/support/scenario_text.hpp"

namespace fs = std::filesystem;
using namespace tideplan;
using namespace tideplan::test;

namespace {

std::size_t lines(const std::string& s) { return std::count(s.begin(), s.end(), '\n'); }

}  // namespace

TEST_CASE("a value quoted into an error is shown on one short line") {
  const fs::path dir = temp_dir("fault-long-value");
  ModelFixture f;
  f.times_s = every_10min(4);
  f.time_units = "fortnights\nsince " + std::string(100000, 'x');
  write_delft3d((dir / "map.nc").string(), f);
  write_text(dir / "s.yaml", scenario_around_middle(f, (dir / "map.nc").string(), "delft3d", (dir / "out").string()).yaml());
  const ProgramRun r = run_in(dir, {std::string(TIDEPLAN_BIN_DIR) + "/tideplan-ingest", "--scenario", (dir / "s.yaml").string()});
  INFO(r.output.substr(0, 2000));
  CHECK(r.status == 2);
  CHECK(lines(r.output) == 1);
  CHECK(r.output.size() < 1200);
  CHECK_THAT(r.output, Catch::Contains("fortnights\\x0asince xxx") && Catch::Contains(" characters)"));
}
