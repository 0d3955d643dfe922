// Terminal condition hold_last and forecasts with a single time.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/solver/value_solver.hpp"
#include "tests/support/error_stats.hpp"
#include "tests/support/exact_solutions.hpp"
#include "tests/support/fixtures.hpp"

using namespace tideplan;
using namespace tideplan::test;

TEST_CASE("hold_last: a steady current held after the horizon gives the steady answer at every departure") {
  // With a steady current, V does not depend on the departure time once nothing expires.
  std::vector<double> times{0, 1800, 3600};
  const FlowField flow = uniform_flow(101, 101, 100, times, [](double) { return std::pair{0.4, 0.2}; });
  const TargetDisc target{6000, 5000, 100};
  SolverSettings s;
  s.terminal = TerminalCondition::hold_last;
  const DepartureWindow w = DepartureWindow::from_duration(0, 3600, 600, 0);
  const ValueFunction V = solve_value_function(flow, target, 1.0, w, s);
  for (std::size_t k : {std::size_t(0), V.departures.size() - 1}) {
    const ErrorStats e = measure(V, [&](std::size_t kk, int i, int j) {
      if (kk != k) return -1.0;
      return exact_uniform_steady(V.grid.x(i), V.grid.y(j), 6000, 5000, 100, 1.0, 0.4, 0.2);
    });
    INFO("departure " << k << ": " << e.str());
    CHECK(e.count > 9000);  // everything is reachable: nothing expires
    CHECK(e.mean_rel < 0.006);
    CHECK(e.max_abs_s < 120);
  }
}

TEST_CASE("a forecast with a single time uses the steady solver for every departure") {
  const FlowField flow = uniform_flow(101, 101, 100, {0.0}, [](double) { return std::pair{0.0, 0.3}; });
  const TargetDisc target{5000, 5000, 100};
  const DepartureWindow w = DepartureWindow::from_duration(0, 1200, 600, 0);
  SolveReport rep;
  const ValueFunction V = solve_value_function(flow, target, 1.0, w, SolverSettings{}, {}, &rep);
  CHECK(rep.steady_sweeps > 0);
  REQUIRE(V.departures.size() == 3);
  for (int i : {0, 30, 70, 100})
    CHECK(V.at(2, i, 20) == V.at(0, i, 20));
  CHECK(V.at(0, 50, 0) == Approx(exact_uniform_steady(5000, 0, 5000, 5000, 100, 1.0, 0.0, 0.3)).epsilon(0.01));
}
