#include <catch2/catch.hpp>

#include "core/clock.hpp"

using namespace tideplan;

TEST_CASE("ISO 8601 UTC times parse to seconds since 1970 and back") {
  REQUIRE(parse_iso8601("1970-01-01T00:00:00Z").value() == 0.0);
  REQUIRE(parse_iso8601("2018-09-13T23:27Z").value() == 1536881220.0);
  REQUIRE(parse_iso8601("2018-09-14T01:27:00+02:00").value() == 1536881220.0);
  REQUIRE(parse_iso8601("2000-02-29").value() == 951782400.0);
  REQUIRE_FALSE(parse_iso8601("2018-13-01T00:00Z"));
  REQUIRE_FALSE(parse_iso8601("yesterday"));
  REQUIRE(format_iso8601(1536881220.0) == "2018-09-13T23:27Z");
  REQUIRE(format_iso8601(1536881225.0) == "2018-09-13T23:27:05Z");
}

TEST_CASE("durations such as 12h, 10min, 90s") {
  REQUIRE(parse_duration_s("12h").value() == 43200.0);
  REQUIRE(parse_duration_s("10min").value() == 600.0);
  REQUIRE(parse_duration_s("90s").value() == 90.0);
  REQUIRE(parse_duration_s("1h30min").value() == 5400.0);
  REQUIRE(parse_duration_s("2d").value() == 172800.0);
  REQUIRE_FALSE(parse_duration_s("12"));
  REQUIRE_FALSE(parse_duration_s("-5min"));
  REQUIRE_FALSE(parse_duration_s("10 minutes"));
  CHECK(parse_duration_s(" 1.5 h 10 min 30s ").value() == 6030.0);
  CHECK(parse_duration_s("0.5d").value() == 43200.0);
  for (const char* bad : {"", "  ", "h", "1.h", ".5h", "1m", "1hh", "1h 2", "1h,2min", "1e3s", "12 h x"})
    CHECK_FALSE(parse_duration_s(bad));
  // A long digit run that is not a duration is refused in one pass (std::regex took seconds).
  CHECK_FALSE(parse_duration_s(std::string(20000, '1') + " " + std::string(20000, '0') + "h"));
}

TEST_CASE("durations written for people: to the nearest minute from an hour on, never 60 minutes") {
  CHECK(format_duration(7551.6) == "2h 06min");  // 2 h 5 min 52 s (the sado-energy plan)
  CHECK(format_duration(7529) == "2h 05min");
  CHECK(format_duration(7190) == "2h 00min");    // 1 h 59 min 50 s
  CHECK(format_duration(7230) == "2h 01min");    // half a minute: up
  CHECK(format_duration(7229.6) == "2h 00min");  // not 2h 01min by way of 7230 s
  CHECK(format_duration(3599.6) == "1h 00min");
  CHECK(format_duration(5400) == "1h 30min");
  CHECK(format_duration(-139) == "-2min 19s");
  CHECK(format_duration(59.4) == "59s");
}
