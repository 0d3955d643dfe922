// The travel depth as a state (core/solver/depth_solver.hpp): against case D
// (tests/support/exact_solutions.hpp), two depths with different uniform steady currents, with
// free changes of depth and with a change that takes time; and one depth against the 2-D solve.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

#include "core/solver/depth_solver.hpp"
#include "tests/support/error_stats.hpp"
#include "tests/support/exact_solutions.hpp"
#include "tests/support/fixtures.hpp"

using namespace tideplan;
using namespace tideplan::test;

namespace {

// 10 km square at 100 m, target R = 100 m at (6000, 5000); departures over 2 h, a 10 h margin.
// Surface: 0.5 m/s east (the ebb); 12 m down: 0.35 m/s north-west, against it (the
// up-estuary bottom water). Vehicle 1 m/s: which depth is faster depends on the direction to
// the target, and between the two directions mixing both beats either.
constexpr double kSpeed = 1.0;
const Move kSurface{0.5, 0.0, kSpeed}, kBottom{-0.25, 0.25, kSpeed};
const TargetDisc kTarget{6000, 5000, 100};
const DepartureWindow kWindow = DepartureWindow::from_duration(0, 7200, 1800, 10 * 3600);

FlowField steady(const Move& m) {
  return uniform_flow(101, 101, 100, every(3600, 12 * 3600.0), [&](double) { return std::pair{m.wx_mps, m.wy_mps}; });
}

ErrorStats against_case_d(const ValueFunction& V, std::size_t start, const TravelDepths& depths) {
  const std::vector<Move> moves{kSurface, kBottom};
  const std::vector<double> change{depths.change_time_s(start, 0), depths.change_time_s(start, 1)};
  return measure(V, [&](std::size_t, int i, int j) {
    const double x = V.grid.x(i), y = V.grid.y(j);
    if (std::hypot(x - kTarget.x_m, y - kTarget.y_m) > 4000) return -1.0;
    return exact_depth_uniform(x, y, kTarget.x_m, kTarget.y_m, kTarget.radius_m, moves, start, change);
  }, 3);
}

}  // namespace

TEST_CASE("travel depth: free changes of depth give the hull of both depths' moves (case D)", "[depth][exact]") {
  const std::vector<FlowField> flows{steady(kSurface), steady(kBottom)};
  TravelDepths depths;
  depths.depths_m = {2, 12};  // vertical speed +inf: a change takes no time
  const SolverSettings settings;
  const std::vector<ValueFunction> V = solve_depth_value_functions(flows, depths, kTarget, kSpeed, kWindow, settings);
  REQUIRE(V.size() == 2);
  for (std::size_t a = 0; a < 2; ++a) {
    const ErrorStats e = against_case_d(V[a], a, depths);
    std::printf("free changes, start at depth %zu: %s\n", a, e.str().c_str());
    CHECK(e.count > 1000);
    CHECK(e.mean_rel < 0.003);
    CHECK(e.max_abs_s < 30);
  }
  // South-south-west of the target neither depth's current helps much, and a mix of both
  // (north-west at the bottom, east at the surface) beats either held.
  const int i = 50, j = 15;  // (5000, 1500)
  const double surface = exact_uniform_steady(5000, 1500, 6000, 5000, 100, kSpeed, kSurface.wx_mps, kSurface.wy_mps);
  const double bottom = exact_uniform_steady(5000, 1500, 6000, 5000, 100, kSpeed, kBottom.wx_mps, kBottom.wy_mps);
  const double mixed = exact_hull_gauge(1000, 3500, 100, {kSurface, kBottom});
  std::printf("3.6 km SSW: surface %.0f s, bottom %.0f s, both %.0f s (solver %.0f s)\n", surface, bottom, mixed,
              double(V[0].at(0, i, j)));
  CHECK(mixed < std::min(surface, bottom) - 50);
  CHECK(V[0].at(0, i, j) == Approx(mixed).epsilon(0.005));
  CHECK(V[0].at(0, i, j) == Approx(V[1].at(0, i, j)).epsilon(1e-6));
}

TEST_CASE("travel depth: a change of depth that takes time, against the two-leg answer (case D)", "[depth][exact]") {
  const std::vector<FlowField> flows{steady(kSurface), steady(kBottom)};
  TravelDepths depths;
  depths.depths_m = {2, 62};
  depths.vertical_speed_mps = 0.2;  // 300 s for a change: of the order of the solver's step
  const SolverSettings settings;
  const std::vector<ValueFunction> V = solve_depth_value_functions(flows, depths, kTarget, kSpeed, kWindow, settings);
  for (std::size_t a = 0; a < 2; ++a) {
    const ErrorStats e = against_case_d(V[a], a, depths);
    std::printf("300 s changes, start at depth %zu: %s\n", a, e.str().c_str());
    CHECK(e.count > 1000);
    CHECK(e.mean_rel < 0.003);
    CHECK(e.max_abs_s < 30);
  }
  // Both kinds of cell are there: ones where the change pays (V below the start depth's own
  // time by more than a minute) and ones where it does not (V that time).
  for (std::size_t a = 0; a < 2; ++a) {
    const Move& m = a == 0 ? kSurface : kBottom;
    int pays = 0, stays = 0;
    for (int j = 10; j < 91; j += 5)
      for (int i = 10; i < 91; i += 5) {
        const double x = V[a].grid.x(i), y = V[a].grid.y(j);
        if (std::hypot(x - kTarget.x_m, y - kTarget.y_m) < 500) continue;
        const double held = exact_uniform_steady(x, y, kTarget.x_m, kTarget.y_m, kTarget.radius_m, kSpeed, m.wx_mps, m.wy_mps);
        const double v = V[a].at(0, i, j);
        pays += v < held - 60;
        stays += std::fabs(v - held) < 0.005 * held;
      }
    std::printf("start at depth %zu: the change pays at %d cells, not at %d\n", a, pays, stays);
    CHECK(pays > 20);
    CHECK(stays > 20);
  }
}

TEST_CASE("travel depth: one depth is the 2-D solve bit for bit", "[depth]") {
  const TideUniform tide;
  const FlowField flow = tidal_flow(tide, 51, 200, every(1800, 14 * 3600.0));
  TravelDepths depths;
  depths.depths_m = {5};
  depths.vertical_speed_mps = 0.3;
  const TargetDisc target{8000, 5000, 100};
  const DepartureWindow window = DepartureWindow::from_duration(0, 6 * 3600, 600, 6 * 3600);
  const SolverSettings settings;
  const std::vector<ValueFunction> V = solve_depth_value_functions({flow}, depths, target, 1.0, window, settings);
  const ValueFunction flat = solve_value_function(flow, target, 1.0, window, settings);
  REQUIRE(V.size() == 1);
  CHECK(V[0].seconds == flat.seconds);
  CHECK(V[0].en_route_seconds == flat.en_route_seconds);
  CHECK(V[0].shore_seconds == flat.shore_seconds);
}

TEST_CASE("travel depth: depths and currents that do not match are refused", "[depth]") {
  const std::vector<FlowField> flows{steady(kSurface), steady(kBottom)};
  TravelDepths depths;
  depths.depths_m = {2};
  CHECK_THROWS_WITH(solve_depth_value_functions(flows, depths, kTarget, kSpeed, kWindow, {}),
                    Catch::Contains("1 depths but 2 forecasts"));
  depths.depths_m = {12, 2};
  CHECK_THROWS_WITH(solve_depth_value_functions(flows, depths, kTarget, kSpeed, kWindow, {}),
                    Catch::Contains("strictly ascending"));
  depths.depths_m = {2, 12};
  depths.vertical_speed_mps = 0;
  CHECK_THROWS_WITH(solve_depth_value_functions(flows, depths, kTarget, kSpeed, kWindow, {}),
                    Catch::Contains("vertical speed must be positive"));
}
