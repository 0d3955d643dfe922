#pragma once
// The tiny synthetic scenario (tiny_scenario.hpp) with a rendezvous plan, solved, derived and
// exported once per test process, for the tests that read the exported products back.
#include <catch2/catch.hpp>

#include "tests/support/fixtures.hpp"
#include "tests/support/tiny_scenario.hpp"

namespace tideplan::test {

inline const std::string kTinyRendezvous =
    "deployment:\n  isochrone_step: 10min\n"
    "rendezvous:\n"
    "  - name: meet\n"
    "    leader: {x_m: 481500, y_m: 4250500, departure: \"2018-09-13T00:20Z\"}\n"
    "    band: 5min\n"
    "    followers:\n"
    "      - {name: auv-2, departure: same, start: {x_m: 483800, y_m: 4250600}}\n"
    "      - {name: auv-3, speed_mps: 0.8, departure: free, start: {x_m: 484000, y_m: 4252800}}\n";

// The tiny scenario with `extra` YAML, run through solve, derive and export.
inline TinyScenario exported_scenario(const std::string& name, const std::string& extra) {
  TinyScenario t = make_tiny_scenario(name, extra);
  for (const char* stage : {"tideplan-solve", "tideplan-derive", "tideplan-export"}) {
    const StageRun r = run_stage_exe(stage, "--scenario " + t.yaml.string());
    INFO(r.output);
    REQUIRE(r.status == 0);
  }
  return t;
}

// With the rendezvous plan, once per test process for each of with and without figures.
inline const TinyScenario& exported_tiny_scenario(bool figures = false) {
  auto run = [](bool with_figures) {
    return exported_scenario(with_figures ? "export-figures" : "export-products",
                             kTinyRendezvous + "export:\n  figures: " + (with_figures ? "true" : "false") +
                                 "\n  report: true\n");
  };
  if (figures) {
    static const TinyScenario with = run(true);
    return with;
  }
  static const TinyScenario without = run(false);
  return without;
}

}  // namespace tideplan::test
