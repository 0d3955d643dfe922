// The steady fast-sweeping solver (hold_last terminal condition, single-time forecasts):
// exact cases 1 and 4 within the time-dependent solver's bounds, in a number of sweeps that
// does not grow with the grid.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/solver/value_solver.hpp"
#include "tests/support/error_stats.hpp"
#include "tests/support/exact_solutions.hpp"
#include "tests/support/fixtures.hpp"

using namespace tideplan;
using namespace tideplan::test;

namespace {
constexpr double kCase1MeanRel = 0.002, kCase1MaxS = 60;  // as in test_value_solver_exact.cpp
constexpr double kCase4MeanRel = 0.003, kCase4MaxS = 80;

struct SteadyRun {
  ValueFunction V;
  SteadyReport report;
};

SteadyRun steady(int n, double wx, double wy, bool disc_obstacle) {
  const double h = 10000.0 / (n - 1);
  FlowField flow = uniform_flow(n, n, h, {0.0}, [&](double) { return std::pair{wx, wy}; });
  if (disc_obstacle)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        if (std::hypot(flow.grid.x(i) - 5000, flow.grid.y(j) - 5000) <= 1000) flow.obstacle[flow.grid.index(i, j)] = 1;
  SteadyRun run;
  run.V.grid = flow.grid;
  run.V.departures = {0.0};
  run.V.unreachable_s = 1e6;
  const TargetDisc target{disc_obstacle ? 8000.0 : 6000.0, 5000, 100};
  run.V.seconds = solve_steady_value(flow.grid, flow.u_mps.data(), flow.v_mps.data(), flow.obstacle.data(), target,
                                     1.0, 1e6, SolverSettings{}, &run.report);
  return run;
}
}  // namespace

TEST_CASE("steady solver, case 1: uniform steady current") {
  int sweeps_coarse = 0;
  for (int n : {101, 201}) {
    const SteadyRun run = steady(n, 0.5, -0.3, false);
    const ErrorStats e = measure(run.V, [&](std::size_t, int i, int j) {
      return exact_uniform_steady(run.V.grid.x(i), run.V.grid.y(j), 6000, 5000, 100, 1.0, 0.5, -0.3);
    });
    INFO(n << " x " << n << ": " << e.str() << ", " << run.report.sweeps << " sweeps");
    CHECK(run.report.converged);
    CHECK(run.report.sweeps <= 40);
    if (n == 101) sweeps_coarse = run.report.sweeps;
    else CHECK(run.report.sweeps <= sweeps_coarse + 4);  // does not grow with the grid
    if (n == 201) {
      CHECK(e.mean_rel < kCase1MeanRel);
      CHECK(e.max_abs_s < kCase1MaxS);
    }
  }
}

TEST_CASE("steady solver, case 4: no current, disc obstacle") {
  int sweeps_coarse = 0;
  for (int n : {101, 201}) {
    const SteadyRun run = steady(n, 0, 0, true);
    const ErrorStats e = measure(run.V, [&](std::size_t, int i, int j) {
      const double x = run.V.grid.x(i), y = run.V.grid.y(j);
      if (std::hypot(x - 5000, y - 5000) < 1100) return -1.0;
      return exact_disc_obstacle(x, y, 8000, 5000, 100, 1.0, 5000, 5000, 1000);
    });
    INFO(n << " x " << n << ": " << e.str() << ", " << run.report.sweeps << " sweeps");
    CHECK(run.report.converged);
    if (n == 101) sweeps_coarse = run.report.sweeps;
    else CHECK(run.report.sweeps <= sweeps_coarse + 4);  // does not grow with the grid
    if (n == 201) {
      CHECK(e.mean_rel < kCase4MeanRel);
      CHECK(e.max_abs_s < kCase4MaxS);
    }
  }
}

TEST_CASE("steady solver: a current stronger than the vehicle cuts off what lies downstream") {
  // |w| = 1.5 r eastwards: only points west of the target (upstream) reach it, within the
  // cone |angle| < asin(r / |w|) around the current; the rest is unreachable, never NaN.
  const SteadyRun run = steady(101, 1.5, 0.0, false);
  for (float v : run.V.seconds) REQUIRE(std::isfinite(v));
  const PlaneGrid& g = run.V.grid;
  CHECK(run.V.at(0, 100, 50) >= 1e6 - 1);  // east of the target (6 km, 5 km) + 4 km downstream
  // From (2000, 5000) m, straight down the current to the target: (d - R) / (|w| + r).
  CHECK(run.V.at(0, 20, 50) == Approx((4000 - 100) / 2.5).epsilon(0.01));
  CHECK(g.nx == 101);
}
