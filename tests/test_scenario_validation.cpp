// Scenario files: defaults merged under the scenario, strict keys, errors naming file, line,
// key path and what was expected.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/errors.hpp"
#include "io/scenario/scenario.hpp"
#include "tests/support/scenario_errors.hpp"
#include "tests/support/fixtures.hpp"

using namespace tideplan;
using namespace tideplan::test;

namespace {
const std::string kTarget = "target: {x_m: 5000, y_m: 5000}\n";
}  // namespace

TEST_CASE("a scenario only says what differs from the defaults") {
  const auto dir = temp_dir("scenario-merge");
  write_text(dir / "bay.yaml", kTarget + "vehicle:\n  speed_mps: 1.5\nwindow:\n  start: 2018-09-13T23:27Z\n  duration: 6h\n");
  const Scenario s = load_scenario(dir / "bay.yaml");
  CHECK(s.name == "bay");
  CHECK(s.work_dir == std::filesystem::path("out/bay"));
  CHECK(s.vehicle.speed_mps == 1.5);
  CHECK(s.vehicle.min_depth_m == 0.0);         // from the defaults
  CHECK(s.window.departure_step_s == 600.0);   // default 10min
  CHECK(s.window.duration_s == 21600.0);
  CHECK(s.window.start_kind == WindowSpec::Start::explicit_time);
  CHECK(s.window.start == 1536881220.0);
  CHECK(s.target.radius_m == 100.0);
  CHECK(*s.target.centre.x_m == 5000.0);
  CHECK(s.speeds() == std::vector<double>{1.5});
}

TEST_CASE("unknown keys are errors, with the file, line and key path") {
  const std::string e = scenario_error(kTarget + "vehicle:\n  sped_mps: 1.0\n");
  CHECK_THAT(e, Catch::Contains("s.yaml:3"));
  CHECK_THAT(e, Catch::Contains("unknown key 'vehicle.sped_mps'"));
  CHECK_THAT(e, Catch::Contains("speed_mps"));  // what was expected
  CHECK_THAT(scenario_error(kTarget + "vehical: {}\n"), Catch::Contains("unknown key 'vehical'"));
}

TEST_CASE("wrong types and values name the key and what was expected") {
  std::string e = scenario_error(kTarget + "vehicle:\n  speed_mps: fast\n");
  CHECK_THAT(e, Catch::Contains("s.yaml:3"));
  CHECK_THAT(e, Catch::Contains("'vehicle.speed_mps'"));
  CHECK_THAT(e, Catch::Contains("expected a number"));
  e = scenario_error(kTarget + "vehicle:\n  speed_mps: 0\n");
  CHECK_THAT(e, Catch::Contains("'vehicle.speed_mps': expected a positive number of at most 50 m/s, got '0'"));
  e = scenario_error(kTarget + "window:\n  duration: 12 hours\n");
  CHECK_THAT(e, Catch::Contains("'window.duration': expected a duration such as 12h"));
  e = scenario_error(kTarget + "window:\n  start: 2018-09-33\n");
  CHECK_THAT(e, Catch::Contains("'window.start'"));
  e = scenario_error(kTarget + "solver:\n  terminal: forever\n");
  CHECK_THAT(e, Catch::Contains("'solver.terminal': expected one of unreachable | hold_last"));
  e = scenario_error(kTarget + "vehicle: 1.0\n");
  CHECK_THAT(e, Catch::Contains("'vehicle': expected a mapping"));
  e = scenario_error("target: {lon: -8.8}\n");
  CHECK_THAT(e, Catch::Contains("'target.lat'"));
  e = scenario_error("vehicle: {speed_mps: 1}\n");
  CHECK_THAT(e, Catch::Contains("'target.lon': expected a position"));
  e = scenario_error(kTarget + "forecast: {layout: delft3d, crs: EPSG:4326}\n");  // geographic, not metres
  CHECK_THAT(e, Catch::Contains("'forecast.crs': expected the projected CRS of the model's x/y"));
  e = scenario_error(kTarget + "forecast: {layout: roms, crs: EPSG:999999}\n");
  CHECK_THAT(e, Catch::Contains("'forecast.crs'") && Catch::Contains("'EPSG:999999' is not one GDAL knows"));
}

TEST_CASE("malformed YAML is one line naming the file and line") {
  const std::string e = scenario_error("vehicle: {speed_mps: 1\n");
  CHECK_THAT(e, Catch::Contains("s.yaml:"));
  CHECK_THAT(e, Catch::Contains("malformed YAML"));
  CHECK(e.find('\n') == std::string::npos);
}

TEST_CASE("rendezvous plans: unknown keys inside list items are caught too, speeds are collected") {
  const std::string plan =
      "rendezvous:\n"
      "  - name: meet\n"
      "    leader: {x_m: 1000, y_m: 1000, departure: 2018-09-14T00:00Z}\n"
      "    band: 15min\n"
      "    followers:\n"
      "      - {name: auv-2, speed_mps: 1.5, departure: free}\n";
  const auto dir = temp_dir("scenario-rendezvous");
  write_text(dir / "r.yaml", kTarget + plan);
  const Scenario s = load_scenario(dir / "r.yaml");
  REQUIRE(s.rendezvous.size() == 1);
  CHECK(s.rendezvous[0].band_s == 900.0);
  CHECK(s.rendezvous[0].followers[0].free_departure);
  CHECK(s.speeds() == std::vector<double>{1.0, 1.5});
  const std::string e = scenario_error(kTarget + plan + "      - name: auv-3\n        colour: red\n");
  CHECK_THAT(e, Catch::Contains("unknown key"));
}

TEST_CASE("energy plans: vehicle.cost and vehicle.power are read and checked, key by key") {
  const auto dir = temp_dir("scenario-energy");
  write_text(dir / "bay.yaml", kTarget + "vehicle:\n  speed_mps: 1.2\n  cost: {energy: true, min_speed_mps: 0.4, speeds: 5, "
                                         "battery_wh: 60, pareto_time_weights: [10, 40]}\n  power: {hotel_w: 20}\n");
  const Scenario s = load_scenario(dir / "bay.yaml");
  REQUIRE(s.vehicle.energy);
  const RunningCost c = s.vehicle.energy_cost();
  CHECK(c.speeds_mps == std::vector<double>{0.4, 0.6, 0.8, 1.0, 1.2});
  CHECK(c.rates.front() == Approx(20 + 30 * std::pow(0.4 / 1.4, 3)));  // hotel 20 W, propulsion from the defaults
  CHECK(c.unit == "J");
  CHECK(*s.vehicle.energy->battery_wh == 60);
  CHECK(s.vehicle.energy->pareto_time_weights == std::vector<double>{10, 40});
  CHECK(s.vehicle.energy->time_weight_j_per_s == 0);  // least energy unless weighted
  // Off by default, the keys still checked.
  CHECK_FALSE(load_scenario(std::filesystem::path(TIDEPLAN_SOURCE_DIR) / "scenarios/sado.yaml").vehicle.energy);
  CHECK_THAT(scenario_error(kTarget + "vehicle:\n  cost: {min_speed_mps: 2}\n"),
             Catch::Contains("'vehicle.cost.min_speed_mps': expected a positive number of at most 1 m/s (vehicle.speed_mps)"));
  CHECK_THAT(scenario_error(kTarget + "vehicle:\n  cost: {speeds: 40}\n"),
             Catch::Contains("'vehicle.cost.speeds': expected a number of candidate speeds from 1 to 32"));
  CHECK_THAT(scenario_error(kTarget + "vehicle:\n  cost: {pareto_time_weights: [40, 10]}\n"),
             Catch::Contains("'vehicle.cost.pareto_time_weights[1]': expected time weights in ascending order"));
  CHECK_THAT(scenario_error(kTarget + "vehicle:\n  power: {exponent: 9}\n"),
             Catch::Contains("'vehicle.power.exponent': expected an exponent from 1 to 5"));
  CHECK_THAT(scenario_error(kTarget + "vehicle:\n  cost: {tim_weight: 3}\n"), Catch::Contains("unknown key 'vehicle.cost.tim_weight'"));
}
