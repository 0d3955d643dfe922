// Publication of a run's set (scripts/run-scenario, docs/operations.md): one rename(2) of a
// symlink made under a name of the run's own, a signal during it never costs the published
// set, and a dangling out/NAME link or a stray publication link left by a killed run (or a
// hand) does not break the next run.
#include <catch2/catch.hpp>

#include <filesystem>

#include "tests/support/hostile_paths.hpp"

namespace fs = std::filesystem;
using namespace tideplan;
using namespace tideplan::test;

namespace {

const std::string kQuiet = "export:\n  figures: false\n  report: false\n";

fs::path published_set(const TinyScenario& s) { return s.work.parent_path() / fs::read_symlink(s.work); }

}  // namespace

TEST_CASE("a dangling out/NAME link and a stray publication link do not break the next run") {
  const fs::path dir = temp_dir("hostile-dangling");
  const TinyScenario s = tiny_scenario_at("hostile-dangling-model", dir / "out" / "tiny", dir / "tiny.yaml", kQuiet);
  ProgramRun r = run_scenario_in(dir, s.yaml);
  REQUIRE(r.status == 0);
  const fs::path first = published_set(s);
  r = run_scenario_in(dir, s.yaml);
  REQUIRE(r.status == 0);
  const fs::path second = published_set(s);
  REQUIRE(first != second);
  REQUIRE(fs::exists(first / "run.log"));  // the previous set is kept one run longer

  // What a run killed while publishing left behind: the link points at a set that is gone,
  // and a link made for a publication that never happened.
  fs::remove_all(second);
  fs::create_symlink("tiny.runs/" + second.filename().string(), dir / "out" / ".tiny.next");
  fs::create_symlink("tiny.runs/run-20000101T000000Z-1", dir / "out" / ".tiny.next-1234");
  REQUIRE(fs::is_symlink(s.work));
  REQUIRE_FALSE(fs::exists(s.work));

  r = run_scenario_in(dir, s.yaml);
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.output, Catch::Contains("pointed at a set that is gone; it points at " + first.filename().string()));
  REQUIRE(fs::exists(s.work / "value.nc"));
  CHECK(fs::exists(s.work / "flow.nc"));
  CHECK(fs::exists(s.work / "run.json"));
  CHECK(published_set(s) != first);
  CHECK_FALSE(fs::is_symlink(fs::symlink_status(dir / "out" / ".tiny.next")));
  CHECK_FALSE(fs::is_symlink(fs::symlink_status(dir / "out" / ".tiny.next-1234")));
  REQUIRE(run_scenario_in(dir, s.yaml).status == 0);
}

TEST_CASE("a SIGTERM while the publishing rename runs leaves the new set published and later runs work") {
  const fs::path dir = temp_dir("hostile-publish-signal");
  const TinyScenario s = tiny_scenario_at("hostile-publish-signal-model", dir / "out" / "tiny", dir / "tiny.yaml", kQuiet);
  REQUIRE(run_scenario_in(dir, s.yaml).status == 0);
  const fs::path before = published_set(s);

  // An mv that, once, sends SIGTERM to the script that called it right after its rename(2):
  // the signal the issue reproduced with timing, made certain.
  const fs::path fake = dir / "fake-bin";
  write_text(fake / "mv",
             "#!/bin/bash\n/usr/bin/mv \"$@\"; st=$?\n"
             "for a in \"$@\"; do\n"
             "  if [ \"$a\" = -T ] && [ ! -e \"$MV_MARKER\" ]; then : >\"$MV_MARKER\"; kill -TERM $PPID; fi\n"
             "done\nexit $st\n");
  fs::permissions(fake / "mv", fs::perms::owner_all);
  ProgramRun r = run_in(dir, {"PATH=" + fake.string() + ":/usr/bin:/bin", "MV_MARKER=" + (dir / "signalled").string(),
                              "BIN=" TIDEPLAN_BIN_DIR, kRunScenarioScript, "--from", "solve", s.yaml.string()});
  INFO(r.output);
  REQUIRE(fs::exists(dir / "signalled"));
  CHECK(r.status != 0);
  CHECK_THAT(r.output, Catch::Contains("after its new set was published"));
  REQUIRE(fs::exists(s.work / "value.nc"));  // the link is not dangling
  CHECK(published_set(s) != before);
  CHECK(fs::exists(s.work / "run.json"));
  CHECK(fs::exists(s.work / "run.log"));

  r = run_scenario_in(dir, s.yaml);
  INFO(r.output);
  CHECK(r.status == 0);
  CHECK(fs::exists(s.work / "value.nc"));
}
