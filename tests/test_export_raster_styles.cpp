// The legends of the rasters' QGIS styles: discrete classes on round bounds in the product's
// units (min, h), UTC clock times for time rasters, the gain's classes within its physical
// range, and masks labelled by what they mean rather than "0" and "1".
#include <catch2/catch.hpp>

#include "core/clock.hpp"
#include "io/exports/raster_classes.hpp"
#include "tests/support/exported_scenario.hpp"

using namespace tideplan;
using namespace tideplan::test;

TEST_CASE("raster legends: durations, clock times, gains and bands in the product's own words") {
  RasterStyle duration;
  duration.units = "s", duration.min = 0, duration.max = 17201.6;  // the Sado's time to target
  const auto d = raster_classes(duration);
  REQUIRE(d.size() >= 5);
  REQUIRE(d.size() <= 10);
  CHECK(d.front().label == "0 min – 30 min");
  CHECK(d[2].label == "1 h – 1 h 30");
  CHECK(d.back().upper >= 17201.6);
  CHECK(std::fmod(d.front().upper, 60) == 0);

  RasterStyle clock;
  clock.units = "h", clock.min = 0, clock.max = 12, clock.time_origin = *parse_iso8601("2018-09-13T23:26:58Z");
  const auto c = raster_classes(clock);
  REQUIRE(c.size() >= 6);
  REQUIRE(c.size() <= 10);
  // Round UTC clock times, though the window starts at 23:26:58.
  CHECK(c.front().label == "22:00–00:00 UTC");
  CHECK(c.back().label == "10:00–12:00 UTC");
  CHECK(clock.time_origin + c.front().upper * 3600 == Approx(*parse_iso8601("2018-09-14T00:00Z")));

  RasterStyle gain;
  gain.ramp = ColourRamp::diverging, gain.units = "1", gain.min = -3.5, gain.max = 3.5;  // symmetric as it was
  const auto g = raster_classes(gain);
  CHECK(g.front().label.rfind("-100 to", 0) == 0);  // never below -100 %
  CHECK(g.back().upper == Approx(3.5));
  bool neutral = false;
  for (const auto& k : g) neutral |= k.label == "-10 to +10 % (currents neutral)" && k.colour == "#f7f7f7";
  CHECK(neutral);

  RasterStyle band;
  band.ramp = ColourRamp::mask, band.units = "1", band.band_s = 300;
  const auto b = raster_classes(band);
  REQUIRE(b.size() == 2);
  CHECK(b[0].alpha == 0);
  CHECK(b[1].label == "arrives with the leader ±5 min");
}

TEST_CASE("the exported .qml files carry those legends") {
  const TinyScenario& s = exported_tiny_scenario();
  const std::string deploy = read_text(s.work / "deploy_time.qml");
  CHECK(deploy.find("colorRampType=\"DISCRETE\"") != std::string::npos);
  CHECK(deploy.find(" UTC\"") != std::string::npos);
  CHECK(deploy.find("hours since") == std::string::npos);
  const std::string ttt = read_text(s.work / "time_to_target.qml");
  CHECK(ttt.find(" min\"") != std::string::npos);
  const std::string band = read_text(s.work / "meet_auv-2_band.qml");
  CHECK(band.find("arrives with the leader ±5 min") != std::string::npos);
  const std::string tr = read_text(s.work / "meet_auv-3_tr.qml");
  CHECK(tr.find(" UTC\"") != std::string::npos);
}
