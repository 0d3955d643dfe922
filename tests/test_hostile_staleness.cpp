// Staleness by content (issue 16, 3b): a stage reruns when its inputs differ, by checksum,
// from those its outputs were made from, whatever the file times say (`cp -p`, `rsync -t`);
// a FORECAST glob that matches nothing fails the run with exit 2 and publishes nothing; and
// run.json records the checksum of the forecast that ingest read, not of a file swapped in
// after it.
#include <catch2/catch.hpp>

#include <filesystem>

#include "io/file_checksum.hpp"
#include "tests/support/hostile_paths.hpp"
#include "tests/support/model_fixtures.hpp"
#include "tests/support/scenario_text.hpp"

namespace fs = std::filesystem;
using namespace tideplan;
using namespace tideplan::test;

namespace {

// A small Delft3D forecast at dir/map.nc (another current at dir/other.nc) and a scenario
// over it whose products are quick to make.
struct ForecastScenario {
  fs::path dir, map, other, yaml, work;
};

ForecastScenario forecast_scenario(const std::string& name) {
  ForecastScenario s;
  s.dir = temp_dir(name);
  s.map = s.dir / "map.nc", s.other = s.dir / "other.nc", s.yaml = s.dir / "fc.yaml", s.work = s.dir / "out" / "fc";
  ModelFixture f;
  f.times_s = every_10min(4);
  write_delft3d(s.map.string(), f);
  f.current = [](double, double, double) { return PlaneVector{-0.3, 0.4}; };
  write_delft3d(s.other.string(), f);
  ScenarioText st = scenario_around_middle(f, s.map.string(), "delft3d", s.work.string());
  st.extra = "name: fc\nexport:\n  figures: false\n  report: false\n";
  write_text(s.yaml, st.yaml());
  return s;
}

ProgramRun stage(const ForecastScenario& s, const std::string& name, const std::vector<std::string>& more = {}) {
  std::vector<std::string> argv{std::string(TIDEPLAN_BIN_DIR) + "/tideplan-" + name, "--scenario", s.yaml.string()};
  argv.insert(argv.end(), more.begin(), more.end());
  return run_in(s.dir, argv);
}

// `from` copied onto `to` in place, with `to`'s old modification time: what `cp -p` of an
// older file, or a forecast replaced by `rsync -t`, looks like.
void replace_keeping_time(const fs::path& from, const fs::path& to) {
  const auto time = fs::last_write_time(to) - std::chrono::hours(24);
  fs::copy_file(from, to, fs::copy_options::overwrite_existing);
  fs::last_write_time(to, time);
}

ProgramRun run_scenario(const ForecastScenario& s, const std::string& bin, const std::string& forecast = "") {
  std::vector<std::string> argv{"BIN=" + bin, kRunScenarioScript, s.yaml.string()};
  if (!forecast.empty()) argv.insert(argv.begin(), "FORECAST=" + forecast);
  return run_in(s.dir, argv);
}

}  // namespace

TEST_CASE("a stage is up to date by the checksums of its inputs, not by file times") {
  const ForecastScenario s = forecast_scenario("stale-by-content");
  REQUIRE(stage(s, "ingest").status == 0);
  ProgramRun r = stage(s, "ingest", {"--up-to-date"});
  INFO(r.output);
  CHECK(r.status == 0);
  CHECK(r.output == "up-to-date\n");
  // Another forecast under the same name, older than forecast.nc: it must be ingested.
  const fs::path kept = s.dir / "map-first.nc";
  fs::copy_file(s.map, kept);
  replace_keeping_time(s.other, s.map);
  REQUIRE(fs::last_write_time(s.map) < fs::last_write_time(s.work / "forecast.nc"));
  r = stage(s, "ingest", {"--up-to-date"});
  CHECK(r.status == 3);
  CHECK(r.output == "stale: " + s.map.string() + " changed\n");
  // The same bytes as when it was read, touched newer: nothing to do.
  fs::copy_file(kept, s.map, fs::copy_options::overwrite_existing);
  r = stage(s, "ingest", {"--up-to-date"});
  CHECK(r.status == 0);
  // Outputs of an earlier stage are inputs too; a missing output makes the stage stale.
  REQUIRE(stage(s, "regrid").status == 0);
  CHECK(stage(s, "regrid", {"--up-to-date"}).status == 0);
  fs::remove(s.work / "flow.nc");
  r = stage(s, "regrid", {"--up-to-date"});
  CHECK(r.status == 3);
  CHECK(r.output == "stale: flow.nc is missing\n");
  // The record is sha256sum's format, relative to the work folder inside it.
  const std::string record = read_text(s.work / ".stage-inputs" / "tideplan-regrid.sha256");
  CHECK_THAT(record, Catch::Contains(sha256_file_hex(s.work / "forecast.nc") + "  forecast.nc\n"));
  CHECK_THAT(record, Catch::Contains(sha256_file_hex(s.yaml) + "  " + s.yaml.string() + "\n"));
}

TEST_CASE("a FORECAST glob that matches nothing fails the run with exit 2 and keeps the last set") {
  const ForecastScenario s = forecast_scenario("stale-no-forecast");
  ProgramRun r = run_scenario(s, TIDEPLAN_BIN_DIR);
  INFO(r.output);
  REQUIRE(r.status == 0);
  const fs::path published = fs::read_symlink(s.work);
  const std::string manifest = read_text(s.work / "run.json");
  const std::string none = (s.dir / "nonexistent").string() + "/*.nc";
  r = run_scenario(s, TIDEPLAN_BIN_DIR, none);
  INFO(r.output);
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains("forecast.path: no file matches '" + none + "'"));
  CHECK(fs::read_symlink(s.work) == published);
  CHECK(read_text(s.work / "run.json") == manifest);
  // The forecast replaced by one with an older time is ingested on the next run.
  replace_keeping_time(s.other, s.map);
  r = run_scenario(s, TIDEPLAN_BIN_DIR);
  CHECK(r.status == 0);
  CHECK_THAT(r.output, Catch::Contains("running ingest (" + s.map.string() + " changed)"));
  CHECK_THAT(read_text(s.work / "run.json"), Catch::Contains(sha256_file_hex(s.other)));
}

TEST_CASE("run.json records the checksum of the forecast ingest read, not of one swapped in later") {
  const ForecastScenario s = forecast_scenario("stale-swapped");
  // The stages of this build, but regrid first swaps the forecast for another one.
  const fs::path bin = s.dir / "bin";
  fs::create_directories(bin);
  for (const auto& e : fs::directory_iterator(TIDEPLAN_BIN_DIR))
    if (e.path().filename().string().rfind("tideplan-", 0) == 0 && e.path().filename() != "tideplan-regrid")
      fs::create_symlink(e.path(), bin / e.path().filename());
  write_text(bin / "tideplan-regrid",
             "#!/bin/sh\ncase \" $* \" in *\" --print-io \"*|*\" --up-to-date \"*) ;; *) cp '" + s.other.string() + "' '" +
                 s.map.string() + "' ;; esac\nexec '" + std::string(TIDEPLAN_BIN_DIR) + "/tideplan-regrid' \"$@\"\n");
  fs::permissions(bin / "tideplan-regrid", fs::perms::owner_all);
  const std::string read_by_ingest = sha256_file_hex(s.map);
  const ProgramRun r = run_scenario(s, bin.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  REQUIRE(sha256_file_hex(s.map) == sha256_file_hex(s.other));
  const std::string manifest = read_text(s.work / "run.json");
  CHECK_THAT(manifest, Catch::Contains("\"path\": \"" + s.map.string() + "\",\n      \"bytes\""));
  CHECK_THAT(manifest, Catch::Contains("\"sha256\": \"" + read_by_ingest + "\""));
  CHECK_THAT(manifest, !Catch::Contains(sha256_file_hex(s.other)));
}
