// make bench: the energy solve (the vehicle choosing among 8 speeds from 0.4 to 1.2 m/s, the
// default power model, core/running_cost.hpp) against the minimum-time solve at 1.2 m/s on the
// same grid and window: the uniform tidal current of exact case 2 (201 x 201 at 50 m, 3 h of
// departures every 10 min, 9 h horizon); solver wall time only, best of 3.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/solver/value_solver.hpp"
#include "tests/support/exact_solutions.hpp"
#include "tests/bench/best_of.hpp"
#include "tests/support/fixtures.hpp"

using namespace tideplan;
using namespace tideplan::test;

int main() {
  const TideUniform tide;
  const FlowField flow = tidal_flow(tide, 201, 50, every(300, 12 * 3600.0));
  const TargetDisc target{8000, 5000, 100};
  const DepartureWindow window = DepartureWindow::from_duration(0, 3 * 3600, 600, 6 * 3600);
  const RunningCost energy = RunningCost::energy(PowerModel{}, 0.4, 1.2, 8, 0.0);
  const double time_s = bench::best_of(3, [&] { solve_value_function(flow, target, 1.2, window, SolverSettings{}); });
  const double energy_s = bench::best_of(3, [&] { solve_value_function(flow, target, energy, window, SolverSettings{}); });
  std::printf("energy solve (8 speeds) against minimum time, 201 x 201, 3 h of departures, 9 h horizon\n");
  std::printf("%-24s %8.3f s\n%-24s %8.3f s\n%-24s %8.2f x (issue 18: <= 2.5 x)\n", "minimum time", time_s,
              "energy, 8 speeds", energy_s, "ratio", energy_s / time_s);
  std::printf("{\"bench\":\"energy-8-speeds\",\"time_s\":%.4f,\"energy_s\":%.4f,\"ratio\":%.3f}\n", time_s, energy_s,
              energy_s / time_s);
}
