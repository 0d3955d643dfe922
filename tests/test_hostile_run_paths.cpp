// scripts/run-scenario with a work folder whose path holds spaces, quotes, |, $(...),
// backticks and ;: the run succeeds, log rotation deletes only its own old logs, and no file
// outside the work folder (and its .runs and .lock siblings) changes. A path with a newline is
// refused before anything is touched.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>

#include "tests/support/hostile_paths.hpp"

namespace fs = std::filesystem;
using namespace tideplan;
using namespace tideplan::test;

namespace {

const std::string kQuiet = "export:\n  figures: false\n  report: false\n";

std::set<fs::path> run_folders(const fs::path& work) {
  return {work, fs::path(work.string() + ".runs"), fs::path(work.string() + ".lock")};
}

// Old logs, as 31 earlier runs would have left them, oldest first.
void old_logs(const fs::path& work) {
  const fs::path logs = work.string() + ".runs/logs";
  const auto now = fs::file_time_type::clock::now();
  for (int k = 0; k < 31; ++k) {
    char name[64];
    std::snprintf(name, sizeof name, "run-200001%02dT000000Z-%d.log", k + 1, 100 + k);
    write_text(logs / name, "old\n");
    fs::last_write_time(logs / name, now - std::chrono::hours(24 * (40 - k)));
  }
}

std::size_t log_count(const fs::path& work) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(work.string() + ".runs/logs")) n += e.path().extension() == ".log";
  return n;
}

}  // namespace

TEST_CASE("log rotation with a space in the work path deletes only the oldest logs, nothing beside them") {
  const fs::path dir = temp_dir("hostile-space");
  // The case: /data/tide plan/out/... and a /data/tide beside it.
  const fs::path work = dir / "tide plan" / "out" / "tiny";
  write_text(dir / "tide", "not a log\n");
  write_text(dir / "plan" / "out" / "keep", "not a log\n");
  write_text(dir / "tide plan" / "keep", "not a log\n");
  const TinyScenario s = tiny_scenario_at("hostile-space-model", work, dir / "tide plan" / "tiny.yaml", kQuiet);
  old_logs(work);
  const auto before = snapshot(dir, run_folders(work));
  const ProgramRun r = run_scenario_in(dir, s.yaml);
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(fs::exists(work / "value.nc"));
  CHECK(snapshot(dir, run_folders(work)) == before);
  CHECK(fs::exists(dir / "tide"));
  CHECK(log_count(work) == 30);
  CHECK_FALSE(fs::exists(work.string() + ".runs/logs/run-20000101T000000Z-100.log"));
  CHECK_FALSE(fs::exists(work.string() + ".runs/logs/run-20000102T000000Z-101.log"));
  CHECK(fs::exists(work.string() + ".runs/logs/run-20000103T000000Z-102.log"));
}

TEST_CASE("a work path with quotes, |, $(...), backticks and semicolons runs, publishes and changes nothing outside") {
  const fs::path dir = temp_dir("hostile-chars");
  const fs::path hostile = dir / "a b 'q' \"dq\" |p| $(touch PWN1) `touch PWN2` ; touch PWN3 ; -x";
  const fs::path work = hostile / "out" / "tiny";
  write_text(hostile / "keep", "beside the work folder\n");
  const TinyScenario s = tiny_scenario_at("hostile-chars-model", work, hostile / "tiny.yaml", kQuiet);
  old_logs(work);
  const auto before = snapshot(dir, run_folders(work));
  for (int run = 0; run < 2; ++run) {  // the second run finds a published set and prunes
    const ProgramRun r = run_scenario_in(dir, s.yaml);
    INFO("run " << run << ": " << r.output);
    REQUIRE(r.status == 0);
    REQUIRE(fs::is_symlink(work));
    CHECK(fs::read_symlink(work).string().rfind("tiny.runs/run-", 0) == 0);
    CHECK(fs::exists(work / "value.nc"));
    CHECK(fs::exists(work / "run.json"));
    CHECK(snapshot(dir, run_folders(work)) == before);
    CHECK(files_named(dir, "PWN").empty());
    CHECK(log_count(work) == 30);
  }
  CHECK_THAT(read_text(work / "run.json"), Catch::Contains("\"path\": \"value.nc\""));
}

TEST_CASE("a work path with a newline is refused with exit 2 before anything is created") {
  const fs::path dir = temp_dir("hostile-newline");
  const fs::path work = dir / "a\nb" / "tiny";
  const TinyScenario s = tiny_scenario_at("hostile-newline-model", work, dir / "tiny.yaml", kQuiet);
  const auto before = snapshot(dir);
  const ProgramRun r = run_scenario_in(dir, s.yaml);
  INFO(r.output);
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains("tiny.yaml:2: key 'work_dir': expected a path without control characters"));
  CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);
  CHECK(snapshot(dir) == before);
}
