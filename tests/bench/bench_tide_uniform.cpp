// make bench: exact case 2 of the reference table (uniform tidal current) on 101, 201 and
// 401 points a side; solver wall time only (setup and I/O excluded, as in the reference
// figures), then one JSON line per grid.
#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/solver/value_solver.hpp"
#include "tests/support/error_stats.hpp"
#include "tests/support/exact_solutions.hpp"
#include "tests/support/fixtures.hpp"

using namespace tideplan;
using namespace tideplan::test;

int main() {
  const TideUniform tide;
  std::printf("exact case 2 (uniform tidal current), 10 km square, r = 1 m/s, 12 h window every 10 min\n");
  std::printf("%-16s %8s %8s %12s %10s %10s\n", "grid", "wall_s", "threads", "points/s", "mean_rel%", "max_err_s");
  for (int n : {101, 201, 401}) {
    const double h = 10000.0 / (n - 1);
    std::vector<double> times;
    for (double t = 0; t <= 43200; t += 300) times.push_back(t);
    const FlowField flow = uniform_flow(n, n, h, times, [&](double t) {
      return std::pair{tide.w0 * std::sin(2 * M_PI * t / tide.period_s), tide.wy};
    });
    const TargetDisc target{8000, 5000, 100};
    const DepartureWindow w = DepartureWindow::from_duration(0, 43200, 600, 0);
    double best = 1e9;
    ValueFunction V;
    for (int rep = 0; rep < (n < 401 ? 3 : 1); ++rep) {  // best of 3: the machine is shared
      const auto t0 = std::chrono::steady_clock::now();
      V = solve_value_function(flow, target, 1.0, w, SolverSettings{});
      best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    const int stride = n > 201 ? 4 : n > 101 ? 2 : 1;
    const ErrorStats e = measure(V, [&](std::size_t k, int i, int j) {
      const double t = V.departures[k];
      if (t > 21600) return -1.0;
      const double ex = exact_tide_uniform(tide, t, V.grid.x(i), V.grid.y(j), 8000, 5000, 100, 1.0, 43200 - t);
      return t + ex < 0.9 * 43200 ? ex : -1.0;
    }, stride);
    const int threads = omp_get_max_threads();
    const double points = double(n) * n * w.count;
    char grid[32];
    std::snprintf(grid, sizeof grid, "%dx%dx%d", n, n, w.count);
    std::printf("%-16s %8.3f %8d %12.3g %10.4f %10.2f\n", grid, best, threads, points / best, 100 * e.mean_rel, e.max_abs_s);
    std::printf("{\"bench\":\"tide-uniform\",\"nx\":%d,\"ny\":%d,\"nt\":%d,\"threads\":%d,\"wall_s\":%.4f,"
                "\"mean_rel_err\":%.6f,\"max_err_s\":%.3f}\n",
                n, n, w.count, threads, best, e.mean_rel, e.max_abs_s);
    std::fflush(stdout);
  }
}
