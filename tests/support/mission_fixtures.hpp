#pragma once
// The mission of the brute-force test and of bench_mission: two surveys (30 and 20 min, waiting
// allowed) and a recovery window from 6 h to 7.5 h, on the 10 km square of exact case 2.
#include "core/solver/mission_solver.hpp"

namespace tideplan::test {

inline Mission two_survey_mission() {
  Mission m;
  m.sites.push_back({{3000, 7000, 150}, 1800, true, {}});
  m.sites.push_back({{7000, 6500, 150}, 1200, true, {}});
  m.recovery = {8000, 2500, 150};
  m.recovery_window = {6 * 3600.0, 7.5 * 3600.0};
  return m;
}

}  // namespace tideplan::test
