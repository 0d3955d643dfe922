// make bench: a 3-stage mission (two surveys, then a recovery window) against a single leg on
// the same grid and window, in the uniform tidal current of exact case 2 (201 x 201 at 50 m,
// 3 h of launches every 10 min, 9 h horizon); solver wall time only, best of 3.
#include <cmath>
#include <cstdio>

#include "core/solver/mission_solver.hpp"
#include "tests/support/exact_solutions.hpp"
#include "tests/bench/best_of.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/mission_fixtures.hpp"

using namespace tideplan;
using namespace tideplan::test;

int main() {
  const TideUniform tide;
  const FlowField flow = tidal_flow(tide, 201, 50, every(300, 12 * 3600.0));
  const Mission m = two_survey_mission();
  const DepartureWindow launch = DepartureWindow::from_duration(0, 3 * 3600, 600, 6 * 3600);
  const double single = bench::best_of(3, [&] { solve_value_function(flow, m.recovery, 1.0, launch, SolverSettings{}); });
  const double mission = bench::best_of(3, [&] { solve_mission(flow, m, 1.0, launch, SolverSettings{}); });
  std::printf("3-stage mission, 201 x 201, 3 h of launches, 9 h horizon\n");
  std::printf("%-24s %8.3f s\n%-24s %8.3f s\n%-24s %8.2f x (issue 13: <= 3.5 x)\n", "single leg", single, "mission (3 stages)",
              mission, "ratio", mission / single);
  std::printf("{\"bench\":\"mission-3-stage\",\"single_s\":%.4f,\"mission_s\":%.4f,\"ratio\":%.3f}\n", single, mission,
              mission / single);
}
