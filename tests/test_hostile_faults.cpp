// Faults (issue 16, items 6 and 8): a stage hung inside the NetCDF library is ended by
// run.stage_timeout with one line naming the file it was reading, and the run publishes
// nothing, nor does a run whose stage aborts; a SIGTERM'd stage leaves no .tmp-PID-* file and
// no child process behind; a value quoted into an error stays one short line.
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "tests/support/hostile_paths.hpp"
#include "tests/support/model_fixtures.hpp"
#include "tests/support/process_table.hpp"
#include "tests/support/scenario_text.hpp"
#include "tests/support/tiny_scenario.hpp"

namespace fs = std::filesystem;
using namespace tideplan;
using namespace tideplan::test;

namespace {

std::size_t lines(const std::string& s) { return std::count(s.begin(), s.end(), '\n'); }

std::vector<std::string> temporaries_under(const fs::path& root) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.path().filename().string().rfind(".tmp-", 0) == 0) out.push_back(e.path().string());
  return out;
}

// A forecast that never answers: a named pipe, whose open(2) blocks until a writer comes, as
// HDF5 spins forever in H5HG_read on a corrupted file.
fs::path hanging_forecast(const fs::path& dir) {
  const fs::path fifo = dir / "hangs" / "map.nc";
  fs::create_directories(fifo.parent_path());
  REQUIRE(mkfifo(fifo.c_str(), 0644) == 0);
  return fifo;
}

std::string small_forecast_scenario(const fs::path& dir, const std::string& forecast, const std::string& extra) {
  ModelFixture f;
  f.times_s = every_10min(4);
  write_delft3d((dir / "map.nc").string(), f);
  ScenarioText st = scenario_around_middle(f, forecast, "delft3d", (dir / "out" / "fc").string());
  st.extra = "name: fc\nexport:\n  figures: false\n  report: false\n" + extra;
  return st.yaml();
}

bool running(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return false;
  const auto close = line.rfind(')');
  return close != std::string::npos && line.size() > close + 2 && line[close + 2] != 'Z';
}

// A first run of the small forecast scenario in `dir` that publishes a set: its link and its
// run.json, which the failing run after it must leave as they are.
struct PublishedSet {
  fs::path yaml, work, link;
  std::string manifest;
};
PublishedSet published_run(const fs::path& dir, const std::string& extra) {
  PublishedSet p{dir / "s.yaml", dir / "out" / "fc", {}, {}};
  write_text(p.yaml, small_forecast_scenario(dir, (dir / "map.nc").string(), extra));
  const ProgramRun r = run_in(dir, {"BIN=" TIDEPLAN_BIN_DIR, kRunScenarioScript, p.yaml.string()});
  INFO(r.output);
  REQUIRE(r.status == 0);
  p.link = fs::read_symlink(p.work);
  p.manifest = read_text(p.work / "run.json");
  return p;
}

}  // namespace

TEST_CASE("a stage hung reading a forecast is ended by run.stage_timeout, naming the file") {
  const fs::path dir = temp_dir("fault-stage-timeout");
  const fs::path fifo = hanging_forecast(dir);
  write_text(dir / "s.yaml", small_forecast_scenario(dir, fifo.string(), "run:\n  stage_timeout: 2s\n"));
  const auto start = std::chrono::steady_clock::now();
  // Under timeout(1) so that a stage without a time limit fails the test (124) instead of hanging it.
  const ProgramRun r = run_in(dir, {"/usr/bin/timeout", "30", std::string(TIDEPLAN_BIN_DIR) + "/tideplan-ingest",
                                    "--scenario", (dir / "s.yaml").string()});
  const double took_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  INFO(r.output);
  CHECK(r.status == 1);
  CHECK_THAT(r.output, Catch::Contains("ERROR ingest: run.stage_timeout (2s) reached while reading " + fifo.string() +
                                       "; the stage is ended"));
  CHECK(lines(r.output) == 1);
  CHECK(took_s < 10);
  CHECK_FALSE(fs::exists(dir / "out" / "fc" / "forecast.nc"));
  CHECK(temporaries_under(dir).empty());
}

TEST_CASE("a run whose stage hangs ends non-zero within the time limit and publishes nothing") {
  const fs::path dir = temp_dir("fault-run-timeout");
  const PublishedSet before = published_run(dir, "run:\n  stage_timeout: 3s\n");
  const fs::path fifo = hanging_forecast(dir);
  const ProgramRun r = run_in(dir, {"FORECAST=" + fifo.string(), "BIN=" TIDEPLAN_BIN_DIR, "/usr/bin/timeout", "60",
                                    kRunScenarioScript, before.yaml.string()});
  INFO(r.output);
  CHECK(r.status == 1);
  CHECK_THAT(r.output, Catch::Contains("run.stage_timeout (3s) reached while reading " + fifo.string()));
  CHECK_THAT(r.output, Catch::Contains("failed in stage ingest"));
  CHECK(fs::read_symlink(before.work) == before.link);
  CHECK(read_text(before.work / "run.json") == before.manifest);
}

TEST_CASE("a run whose stage aborts (SIGABRT, as HDF5 inside nc_open on one corrupted file) ends non-zero and publishes nothing") {
  const fs::path dir = temp_dir("fault-run-abort");
  const PublishedSet before = published_run(dir, "");
  // The stages of this build, but ingest aborts where it would open the forecast (the library
  // fault cannot be had on demand: the corrupted file of the issue is not at hand).
  const fs::path bin = dir / "bin";
  fs::create_directories(bin);
  for (const auto& e : fs::directory_iterator(TIDEPLAN_BIN_DIR))
    if (e.path().filename().string().rfind("tideplan-", 0) == 0 && e.path().filename() != "tideplan-ingest")
      fs::create_symlink(e.path(), bin / e.path().filename());
  write_text(bin / "tideplan-ingest",
             "#!/bin/bash\n"
             "for a in \"$@\"; do [ \"$a\" = --print-io ] && exec " TIDEPLAN_BIN_DIR "/tideplan-ingest \"$@\"; done\n"
             "for a in \"$@\"; do [ \"$a\" = --up-to-date ] && { echo 'stale: a new forecast'; exit 3; }; done\n"
             "kill -ABRT $$\n");
  fs::permissions(bin / "tideplan-ingest", fs::perms::owner_all);
  const ProgramRun r = run_in(dir, {"BIN=" + bin.string(), kRunScenarioScript, before.yaml.string()});
  INFO(r.output);
  CHECK(r.status == 1);
  CHECK_THAT(r.output, Catch::Contains("tideplan-ingest exited with status 134"));
  CHECK_THAT(r.output, Catch::Contains("failed in stage ingest"));
  CHECK(fs::read_symlink(before.work) == before.link);
  CHECK(read_text(before.work / "run.json") == before.manifest);
  CHECK(files_named(dir / "out", ".tmp-").empty());
}

TEST_CASE("a SIGTERM'd stage leaves no .tmp-PID-* file") {
  const fs::path dir = temp_dir("fault-sigterm-temporaries");
  write_text(dir / "syn.yaml", "work_dir: " + (dir / "out").string() +
                                   "\nforecast:\n  layout: delft3d\n  synthetic:\n    enabled: true\n"
                                   "    start: \"2018-09-10T00:00Z\"\n    duration: 12d\n    land_mask: " +
                                   std::string(TIDEPLAN_SOURCE_DIR) + "/scenarios/sado/land_mask_1arcsec.tif" +
                                   "\ntarget: {lon: -8.80, lat: 38.47}\n");
  BackgroundRun run({std::string(TIDEPLAN_BIN_DIR) + "/tideplan-synth-forecast", "--scenario", (dir / "syn.yaml").string()});
  REQUIRE(run.wait_for("water cells", 60));  // the grid is built; the map file is being written
  bool writing = false;
  for (int k = 0; k < 200 && !writing; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    writing = fs::exists(dir / "out" / "synthetic") && !temporaries_under(dir / "out").empty();
  }
  REQUIRE(writing);
  kill(run.pid(), SIGTERM);
  const int status = run.wait_exit();
  INFO(run.output());
  CHECK(status == 128 + SIGTERM);
  CHECK_THAT(run.output(), Catch::Contains("ERROR synth-forecast: stopped by SIGTERM"));
  CHECK(temporaries_under(dir).empty());
  CHECK_FALSE(fs::exists(dir / "out" / "synthetic" / "sado-map.nc"));
}

TEST_CASE("after SIGTERM during export, make_figures.py is ended too") {
  const TinyScenario s = make_tiny_scenario("fault-sigterm-figures");
  for (const char* stage : {"tideplan-solve", "tideplan-derive"})
    REQUIRE(run_stage_exe(stage, "--scenario " + s.yaml.string()).status == 0);
  BackgroundRun run({std::string(TIDEPLAN_BIN_DIR) + "/tideplan-export", "--scenario", s.yaml.string()});
  REQUIRE(run.wait_for("figures: /usr/bin/python3", 120));
  std::vector<pid_t> figures;
  for (int k = 0; k < 100 && figures.empty(); ++k) {
    figures = children_of(run.pid());
    if (figures.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  REQUIRE(figures.size() == 1);
  // and the workers that draw the figures (make_figures.py forks them once it has read the products)
  for (int k = 0; k < 200 && figures.size() == 1; ++k) {
    for (pid_t w : children_of(figures[0])) figures.push_back(w);
    if (figures.size() == 1) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  CHECK(figures.size() > 1);
  kill(run.pid(), SIGTERM);  // the stage only, as run-scenario's on_signal does
  const int status = run.wait_exit();
  INFO(run.output());
  CHECK(status == 128 + SIGTERM);
  for (pid_t p : figures) {
    bool ended = false;
    for (int k = 0; k < 100 && !ended; ++k) {
      ended = !running(p);
      if (!ended) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    CHECK(ended);
    if (!ended) kill(p, SIGKILL);
  }
  CHECK(temporaries_under(s.work).empty());
}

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
