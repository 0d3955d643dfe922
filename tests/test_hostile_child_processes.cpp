// A scenario file is untrusted input (docs/operations.md, "Threat model"): no text of it, nor
// of the work folder's path, ever reaches a shell. The stages validate the scenario's name as
// a plain word and run their child processes (export's figures) from an argument vector.
#include <catch2/catch.hpp>

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <thread>

#include "io/child_process.hpp"
#include "tests/support/background_run.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/process_table.hpp"
#include "tests/support/tiny_scenario.hpp"

namespace fs = std::filesystem;
using namespace tideplan;
using namespace tideplan::test;

namespace {

// Runs a stage with `dir` as its current folder, where a `touch PWN` would leave its file.
StageRun run_in(const fs::path& dir, const std::string& stage, const fs::path& yaml) {
  BackgroundRun run({"/usr/bin/env", "-C", dir.string(), std::string(TIDEPLAN_BIN_DIR) + "/" + stage, "--scenario",
                     yaml.string()});
  StageRun r;
  r.status = run.wait_exit();
  r.output = run.output();
  return r;
}

std::size_t lines(const std::string& s) { return std::count(s.begin(), s.end(), '\n'); }

// The tiny scenario's YAML with its work_dir replaced by `work` and a name line in front.
std::string tiny_yaml(const TinyScenario& s, const std::string& name_line, const std::string& work) {
  std::string yaml = read_text(s.yaml);
  const auto at = yaml.find("name: tiny\nwork_dir: " + s.work.string() + "\n");
  REQUIRE(at == 0);
  yaml.erase(0, ("name: tiny\nwork_dir: " + s.work.string() + "\n").size());
  return name_line + (work.empty() ? "" : "work_dir: \"" + work + "\"\n") + yaml;
}

}  // namespace

TEST_CASE("a scenario name that is shell code is refused with exit 2 by every stage, and nothing runs") {
  TinyScenario s = make_tiny_scenario("hostile-name", "export:\n  figures: true\n  report: false\n");
  const fs::path dir = s.folder;
  const std::string payload = "x';touch PWN;'";
  // Where the stages would look with the default work_dir, out/NAME: the whole chain could run.
  write_tiny_flow(s, dir / "out" / payload / "flow.nc");
  const fs::path yaml = dir / "inject.yaml";
  write_text(yaml, tiny_yaml(s, "name: \"" + payload + "\"\n", ""));
  for (const char* stage : {"tideplan-solve", "tideplan-derive", "tideplan-export"}) {
    const StageRun r = run_in(dir, stage, yaml);
    INFO(stage << ": " << r.output);
    CHECK(r.status == 2);
    CHECK_THAT(r.output, Catch::Contains("inject.yaml:1: key 'name': expected a plain name"));
    CHECK(lines(r.output) == 1);
  }
  CHECK_FALSE(fs::exists(dir / "PWN"));
  CHECK_FALSE(fs::exists(dir / "out" / payload / "value.nc"));

  // Without a name key the name is the file's stem, validated the same way.
  const fs::path named_by_file = dir / (payload + ".yaml");
  write_text(named_by_file, tiny_yaml(s, "", ""));
  const StageRun r = run_in(dir, "tideplan-solve", named_by_file);
  INFO(r.output);
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains(named_by_file.string() + ": key 'name': expected a plain name") &&
                           Catch::Contains("unset, it is the file's name"));
  CHECK(lines(r.output) == 1);
  CHECK_FALSE(fs::exists(dir / "PWN"));
}

TEST_CASE("a work folder whose path holds a quote and a semicolon still gets its figures, and nothing else runs") {
  TinyScenario s = make_tiny_scenario("hostile-work-path", "export:\n  figures: true\n  report: false\n");
  const fs::path dir = s.folder;
  const fs::path work = dir / "out" / "w';touch PWN;'x" / "tiny";
  const fs::path yaml = dir / "quoted.yaml";
  write_text(yaml, tiny_yaml(s, "name: tiny\n", work.string()));
  s.work = work;
  write_tiny_flow(s, s.work / "flow.nc");
  for (const char* stage : {"tideplan-solve", "tideplan-derive", "tideplan-export"}) {
    const StageRun r = run_in(dir, stage, yaml);
    INFO(stage << ": " << r.output);
    REQUIRE(r.status == 0);
  }
  CHECK(fs::exists(s.work / "figures" / "time_to_target.png"));
  CHECK_FALSE(fs::exists(dir / "PWN"));
  CHECK_FALSE(fs::exists(dir / "out" / "PWN"));
}

// The export starts make_figures.py before it writes the products and tells it to draw when
// they are complete (io/child_process.hpp, StartedProgram).
TEST_CASE("a program started early runs when told, and is ended when never told") {
  const std::string python = "/usr/bin/python3";
  // Told: the child reads the line and ends with the status that line gives it.
  const std::vector<std::string> echo{python, "-c",
                                      "import sys; sys.exit(0 if sys.stdin.readline() == 'draw\\n' else 7)"};
  {
    StartedProgram p(echo);
    p.tell("draw");
    CHECK(p.wait() == 0);
  }
  {
    StartedProgram p(echo);
    p.tell("stop");
    CHECK(p.wait() == 7);
  }
  // Never told (the caller failed half-way): the handle's end ends a child that would wait for
  // ever, promptly, and reaps it.
  const auto t0 = std::chrono::steady_clock::now();
  pid_t waiting = -1;
  {
    StartedProgram p({python, "-c", "import os, time; print(os.getpid(), flush=True); time.sleep(600)"});
    (void)p;
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    for (pid_t c : children_of(getpid(), true)) waiting = c;
    REQUIRE(waiting > 0);
  }
  CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(10));
  CHECK(kill(waiting, 0) != 0);  // gone, and not a zombie of ours either
  CHECK(children_of(getpid(), true).empty());
  // A child that has ended before it is told: telling it raises no SIGPIPE, its status stands.
  StartedProgram gone({python, "-c", "import sys; sys.exit(3)"});
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  gone.tell(std::string(1 << 20, 'x'));  // more than a socket buffer holds
  CHECK(gone.wait() == 3);
}
