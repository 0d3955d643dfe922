// make bench: exact case 2 of the reference table (uniform tidal current) on 101, 201 and
// 401 points a side, and on 801 with one thread; solver wall time only (setup and I/O
// excluded, as in the reference figures), then one JSON line per grid.
#include <omp.h>
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/solver/value_solver.hpp"
#include "tests/support/error_stats.hpp"
#include "tests/support/exact_solutions.hpp"
#include "tests/support/fixtures.hpp"

using namespace tideplan;
using namespace tideplan::test;

namespace {

// The process's resident memory now (VmRSS), MiB.
double resident_mib() {
  std::FILE* f = std::fopen("/proc/self/status", "r");
  if (!f) return 0;
  char line[256];
  double kib = 0;
  while (std::fgets(line, sizeof line, f))
    if (std::sscanf(line, "VmRSS: %lf kB", &kib) == 1) break;
  std::fclose(f);
  return kib / 1024.0;
}

}  // namespace

int main() {
  const TideUniform tide;
  std::printf("exact case 2 (uniform tidal current), 10 km square, r = 1 m/s, 12 h window every 10 min\n");
  std::printf("%-16s %8s %8s %12s %10s %10s %10s %10s\n", "grid", "wall_s", "threads", "points/s", "mean_rel%",
              "max_err_s", "peak_MiB", "solve_MiB");
  // 801 points on one thread last: issue 17's row for a grid that outgrows the cache, with the
  // process's peak memory (which only grows, so it is that run's).
  for (const auto& [n, threads] : {std::pair{101, 0}, std::pair{201, 0}, std::pair{401, 0}, std::pair{801, 1}}) {
    const double h = 10000.0 / (n - 1);
    std::vector<double> times;
    for (double t = 0; t <= 43200; t += 300) times.push_back(t);
    const FlowField flow = uniform_flow(n, n, h, times, [&](double t) {
      return std::pair{tide.w0 * std::sin(2 * M_PI * t / tide.period_s), tide.wy};
    });
    const TargetDisc target{8000, 5000, 100};
    const DepartureWindow w = DepartureWindow::from_duration(0, 43200, 600, 0);
    SolverSettings settings;
    settings.threads = threads;
    const double before_mib = resident_mib();  // the flow field's share of the peak
    double best = 1e9;
    ValueFunction V;
    for (int rep = 0; rep < (n < 401 ? 3 : 1); ++rep) {  // best of 3: the machine is shared
      const auto t0 = std::chrono::steady_clock::now();
      V = solve_value_function(flow, target, 1.0, w, settings);
      best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    const int stride = n > 401 ? 8 : n > 201 ? 4 : n > 101 ? 2 : 1;
    const ErrorStats e = measure(V, [&](std::size_t k, int i, int j) {
      const double t = V.departures[k];
      if (t > 21600) return -1.0;
      const double ex = exact_tide_uniform(tide, t, V.grid.x(i), V.grid.y(j), 8000, 5000, 100, 1.0, 43200 - t);
      return t + ex < 0.9 * 43200 ? ex : -1.0;
    }, stride);
    const int used = threads > 0 ? threads : omp_get_max_threads();
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    const double peak_mib = ru.ru_maxrss / 1024.0;  // KiB on Linux
    const double solver_mib = peak_mib - before_mib;  // what the solve added to what was resident
    const double points = double(n) * n * w.count;
    char grid[32];
    std::snprintf(grid, sizeof grid, "%dx%dx%d", n, n, w.count);
    std::printf("%-16s %8.3f %8d %12.3g %10.4f %10.2f %10.0f %10.0f\n", grid, best, used, points / best,
                100 * e.mean_rel, e.max_abs_s, peak_mib, solver_mib);
    std::printf("{\"bench\":\"tide-uniform\",\"nx\":%d,\"ny\":%d,\"nt\":%d,\"threads\":%d,\"wall_s\":%.4f,"
                "\"mean_rel_err\":%.6f,\"max_err_s\":%.3f,\"peak_mib\":%.0f,\"solve_mib\":%.0f}\n",
                n, n, w.count, used, best, e.mean_rel, e.max_abs_s, peak_mib, solver_mib);
    std::fflush(stdout);
  }
}
