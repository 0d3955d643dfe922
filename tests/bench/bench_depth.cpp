// make bench: the travel-depth solve with K = 1, 2, 3, 4 depths (each a uniform tidal current of
// exact case 2 scaled by its depth's share of a 1/7 power-law profile, changes of depth at
// 0.3 m/s over 4 m steps) against the 2-D solve on the same grid and window (201 x 201 at 50 m,
// 3 h of departures every 10 min, 9 h horizon); solver wall time only, best of 3. Issue 15's
// goal: K depths <= 1.3 K x the 2-D solve.
#include <cmath>
#include <cstdio>

#include "core/solver/depth_solver.hpp"
#include "tests/bench/best_of.hpp"
#include "tests/support/exact_solutions.hpp"
#include "tests/support/fixtures.hpp"

using namespace tideplan;
using namespace tideplan::test;

int main() {
  const TideUniform tide;
  const TargetDisc target{8000, 5000, 100};
  const DepartureWindow window = DepartureWindow::from_duration(0, 3 * 3600, 600, 6 * 3600);
  std::vector<FlowField> flows;
  std::vector<double> z;
  for (int k = 0; k < 4; ++k) {
    TideUniform at = tide;
    const double share = std::pow(1 - (2 + 4.0 * k) / 20, 1.0 / 7) * 8 / 7;  // in 20 m of water
    at.w0 *= share, at.wy *= share;
    flows.push_back(tidal_flow(at, 201, 50, every(300, 12 * 3600.0)));
    z.push_back(2 + 4.0 * k);
  }
  const double flat_s = bench::best_of(3, [&] { solve_value_function(flows[0], target, 1.0, window, SolverSettings{}); });
  std::printf("travel-depth solve against the 2-D solve, 201 x 201, 3 h of departures, 9 h horizon\n");
  std::printf("%-24s %8.3f s\n", "2-D", flat_s);
  for (std::size_t K = 1; K <= 4; ++K) {
    TravelDepths depths;
    depths.depths_m.assign(z.begin(), z.begin() + K);
    depths.vertical_speed_mps = 0.3;
    const std::vector<FlowField> some(flows.begin(), flows.begin() + K);
    const double s = bench::best_of(3, [&] {
      solve_depth_value_functions(some, depths, target, 1.0, window, SolverSettings{});
    });
    std::printf("%-24s %8.3f s  %5.2f x the 2-D solve = %.2f K (issue 15: <= 1.3 K)\n",
                (std::to_string(K) + " depths").c_str(), s, s / flat_s, s / flat_s / K);
    std::printf("{\"bench\":\"depth-%zu\",\"flat_s\":%.4f,\"depth_s\":%.4f,\"per_depth\":%.3f}\n", K, flat_s, s,
                s / flat_s / K);
  }
}
