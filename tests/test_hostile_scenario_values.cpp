// Scenario values that used to escape validation: each is refused by the stage with exit 2
// and one line naming the file, line, key and what was expected, never "failed: stod" or a
// yaml-cpp conversion error (exit 1), an overflow of the OpenMP stack, or a date rolled into
// the next month; YAML anchors and aliases are refused before anything expands them.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>

#include "core/errors.hpp"
#include "io/scenario/scenario.hpp"
#include "tests/support/scenario_errors.hpp"
#include "tests/support/hostile_paths.hpp"

namespace fs = std::filesystem;
using namespace tideplan;
using namespace tideplan::test;

namespace {

const std::string kTarget = "target: {x_m: 5000, y_m: 5000}\n";

// The one line tideplan-solve says about a scenario of `yaml`, and its exit status.
ProgramRun solve_with(const std::string& yaml) {
  const fs::path dir = temp_dir("hostile-values");
  write_text(dir / "s.yaml", yaml);
  return run_in(dir, {std::string(TIDEPLAN_BIN_DIR) + "/tideplan-solve", "--scenario", (dir / "s.yaml").string()});
}

void check_refused(const std::string& yaml, const std::string& where, const std::string& says) {
  const ProgramRun r = solve_with(yaml);
  INFO(yaml << "\n=> " << r.output);
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains("s.yaml:" + where) && Catch::Contains(says));
  CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);
  CHECK(r.output.size() < 400);
}

}  // namespace

TEST_CASE("a duration beyond a double, or beyond 3650 days, names the file, key and what was expected") {
  check_refused(kTarget + "window:\n  duration: 1" + std::string(400, '0') + "h\n", "3: key 'window.duration'",
                "expected a duration such as 12h, 10min or 90s");
  check_refused(kTarget + "window:\n  arrival_margin: 4000d\n", "3: key 'window.arrival_margin'",
                "expected a duration of at most 3650d");
  check_refused(kTarget + "window:\n  duration: 3650d\n  departure_step: 1s\n", "4: key 'window.departure_step'",
                "at most 100000 departures");
  CHECK(scenario_error(kTarget + "window:\n  duration: 3650d\n  departure_step: 1h\n").empty());
}

TEST_CASE("a list or a mapping where a key name is expected names where it is") {
  check_refused(kTarget + "vehicle: {? [a]: 1}\n", "2: under key 'vehicle'", "expected a key name of letters, digits and _");
  check_refused("? [a, b]\n: 1\n" + kTarget, "1: at the top", "expected a key name");
  check_refused(kTarget + "forecast: {variables: {? {x: 1}: u}}\n", "2: under key 'forecast.variables'",
                "expected a key name");
  check_refused(kTarget + "rendezvous:\n  - {? [x]: 1}\n", "3: under key 'rendezvous[0]'", "expected a key name");
}

TEST_CASE("solver.threads is a count from 0 to 1024") {
  check_refused(kTarget + "solver:\n  threads: 100000000\n", "3: key 'solver.threads'",
                "expected 0 (all cores) or a count from 1 to 1024");
  CHECK_THAT(scenario_error(kTarget + "solver: {threads: 1025}\n"), Catch::Contains("'solver.threads'"));
  CHECK_THAT(scenario_error(kTarget + "solver: {threads: -1}\n"), Catch::Contains("'solver.threads'"));
  CHECK(scenario_error(kTarget + "solver: {threads: 1024}\n").empty());
  CHECK(scenario_error(kTarget + "solver: {threads: 0}\n").empty());
}

TEST_CASE("YAML anchors and aliases are refused, an alias bomb in a free key included") {
  std::string bomb = kTarget + "forecast:\n  variables:\n    a: &a [x, x, x, x, x, x, x, x, x]\n";
  for (char c = 'b'; c <= 'j'; ++c) {
    const std::string prev(1, char(c - 1));
    bomb += std::string("    ") + c + ": &" + c + " [*" + prev + ", *" + prev + ", *" + prev + ", *" + prev + ", *" +
            prev + ", *" + prev + ", *" + prev + ", *" + prev + ", *" + prev + "]\n";
  }
  check_refused(bomb, "4: an anchor (&name)", "YAML anchors and aliases are not accepted in a scenario");
  check_refused(kTarget + "vehicle:\n  name: &n auv\n", "3: an anchor", "not accepted");
  check_refused(kTarget + "x: &x\n  a: 1\nvehicle: *x\n", "2: an anchor", "not accepted");
}

TEST_CASE("a day its month does not have is refused, not rolled into the next month") {
  check_refused(kTarget + "window:\n  start: 2018-02-31T00:00Z\n", "3: key 'window.start'", "of a day that exists");
  check_refused(kTarget + "deployment:\n  isochrone_departures: [2018-04-31T12:00Z]\n",
                "3: key 'deployment.isochrone_departures[0]'", "of a day that exists");
  CHECK_THAT(scenario_error(kTarget + "window: {start: low_tide, low_tide_after: 2018-06-31, tide_station: {lon: -8.9, lat: 38.5}}\n"),
             Catch::Contains("'window.low_tide_after'"));
  for (const char* bad : {"2018-02-29", "1900-02-29", "2018-13-01", "2018-00-10", "2018-09-00"})
    CHECK_FALSE(parse_calendar_time(bad));
  for (const char* good : {"2016-02-29", "2000-02-29", "2018-12-31T23:59Z", "2018-09-13 23:27"})
    CHECK(parse_calendar_time(good));
  CHECK(*parse_calendar_time("2018-03-01") == *parse_iso8601("2018-03-01"));
}

TEST_CASE("a value is shown on one line and cut short, and a huge scenario file is refused") {
  check_refused(kTarget + "vehicle:\n  speed_mps: \"fast\\nslow\"\n", "3: key 'vehicle.speed_mps'", "'fast\\x0aslow'");
  check_refused(kTarget + "vehicle:\n  speed_mps: " + std::string(100000, '9') + "x\n", "3: key 'vehicle.speed_mps'",
                "... (100001 characters)");
  check_refused(kTarget + "# " + std::string(2 << 20, 'x') + "\n", "", "expected a scenario file of at most 1 MiB");
}

TEST_CASE("speeds, radii, resolutions and depths have upper bounds") {
  check_refused(kTarget + "vehicle:\n  speed_mps: 1000\n", "3: key 'vehicle.speed_mps'",
                "expected a positive number of at most 50 m/s");
  check_refused(kTarget + "area:\n  resolution_m: 1e9\n", "3: key 'area.resolution_m'",
                "expected a positive number of at most 100000 m");
  check_refused("target: {x_m: 5000, y_m: 5000, radius_m: 1e300}\n", "1: key 'target.radius_m'",
                "expected a positive number of at most 100000 m");
  check_refused(kTarget + "vehicle:\n  min_depth_m: 1e6\n", "3: key 'vehicle.min_depth_m'", "at most 11000 m");
  CHECK_THAT(scenario_error(kTarget + "forecast: {synthetic: {resolution_m: 5000}}\n"),
             Catch::Contains("'forecast.synthetic.resolution_m': expected a positive number of at most 1000 m"));
  CHECK_THAT(scenario_error(kTarget + "rendezvous:\n  - {leader: {x_m: 0, y_m: 0, departure: 2018-09-13T23:30Z, speed_mps: 99}}\n"),
             Catch::Contains("'rendezvous[0].leader.speed_mps'"));
  CHECK_THAT(scenario_error(kTarget + "vehicle: {speed_mps: 1e400}\n"), Catch::Contains("'vehicle.speed_mps': expected a number"));
  CHECK(scenario_error(kTarget + "vehicle: {speed_mps: 50}\narea: {resolution_m: 100000}\n").empty());
}

TEST_CASE("vehicle and rendezvous names are plain names (they become parts of file and variable names)") {
  check_refused(kTarget + "vehicle:\n  name: ../../outside\n", "3: key 'vehicle.name'", "expected a plain name");
  check_refused(kTarget + "rendezvous:\n  - name: ../../../tmp/x\n    leader: {x_m: 0, y_m: 0, departure: 2018-09-13T23:30Z}\n",
                "3: key 'rendezvous[0].name'", "expected a plain name");
  check_refused(kTarget +
                    "rendezvous:\n  - leader: {x_m: 0, y_m: 0, departure: 2018-09-13T23:30Z}\n"
                    "    followers:\n      - {name: \"a/b\"}\n",
                "5: key 'rendezvous[0].followers[0].name'", "expected a plain name");
  CHECK(scenario_error(kTarget + "vehicle: {name: lauv-2.b_x}\n").empty());
}

TEST_CASE("a scenario that is not UTF-8 text is refused before the YAML parser (which hung on one)") {
  // Found by fuzz/fuzz_scenario: yaml-cpp looped forever on these 60 bytes.
  const fs::path hang = fs::path(TIDEPLAN_SOURCE_DIR) / "fuzz" / "regressions" / "fuzz_scenario" / "invalid-utf8-hang.yaml";
  const ProgramRun r = run_in(hang.parent_path(), {"/usr/bin/timeout", "20", std::string(TIDEPLAN_BIN_DIR) + "/tideplan-solve",
                                                   "--scenario", hang.string()});
  INFO(r.output);
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains("invalid-utf8-hang.yaml:1: byte 0xff: expected a scenario file of UTF-8 text"));
  check_refused(kTarget + "vehicle:\n  name: \"a\xc3\"\n", "3: byte 0xc3", "expected a scenario file of UTF-8 text");
  check_refused(kTarget + std::string("# a NUL \0 here\n", 15), "2: byte 0x00 (NUL)", "UTF-8 text");
  CHECK(scenario_error(kTarget + "vehicle:\n  name: auv\n# Setúbal, 38.5°N\n").empty());
}

TEST_CASE("a 200 kB time, duration or key is refused in one line, not a crash of std::regex") {
  // libstdc++'s std::regex recursed once per character: a 200 kB window.start or key overflowed
  // the stack (exit 139), and a long digit run in a duration took seconds to refuse.
  const std::string digits(200000, '0');
  check_refused(kTarget + "window:\n  start: 2018-09-13T23:27:00." + digits + "x\n", "3: key 'window.start'",
                "expected an ISO 8601 UTC time");
  check_refused(kTarget + "window:\n  duration: 1" + digits + " " + digits + "h\n", "3: key 'window.duration'",
                "expected a duration such as 12h");
  // (an explicit key: yaml-cpp takes no plain key beyond 1024 characters)
  const std::string long_key = scenario_error(kTarget + "window:\n  ? " + std::string(200000, 'a') + "\n  : 1\n");
  CHECK_THAT(long_key, Catch::Contains("s.yaml:3: under key 'window': expected a key name"));
  CHECK(long_key.size() < 400);
}
