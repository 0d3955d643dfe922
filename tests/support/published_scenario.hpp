#pragma once
// A shipped scenario (scenarios/NAME.yaml) run end to end as an operator runs it
// (scripts/run-scenario: the synthetic forecast, every stage, QGIS's checks and the report)
// into the test build tree, once per test process; its published output folder.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "tests/support/fixtures.hpp"
#include "tests/support/hostile_paths.hpp"

namespace tideplan::test {

inline std::filesystem::path publish_shipped_scenario(const std::string& name) {
  const std::filesystem::path dir = temp_dir(name);
  write_text(dir / (name + ".yaml"), "work_dir: " + (dir / "out" / name).string() + "\n" + shipped_scenario_text(name));
  const ProgramRun r = run_in(dir, {"BIN=" TIDEPLAN_BIN_DIR, kRunScenarioScript, (dir / (name + ".yaml")).string()});
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(r.output.find("found problems") == std::string::npos);  // QGIS's checks
  return dir / "out" / name;
}

}  // namespace tideplan::test
