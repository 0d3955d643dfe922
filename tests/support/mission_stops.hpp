#pragma once
// The stop of a planned mission schedule by name, for the tests that read maps.nc's schedules.
#include <catch2/catch.hpp>

#include <string>

#include "core/products/mission_products.hpp"

namespace tideplan::test {

// The test fails when the schedule has no such stop.
inline const MissionStop& mission_stop(const MissionSchedule& s, const std::string& name) {
  for (const MissionStop& p : s.stops)
    if (p.name == name) return p;
  FAIL("no stop " << name);
  return s.stops.front();
}

}  // namespace tideplan::test
