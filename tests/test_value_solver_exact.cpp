// The time-dependent solver against exact cases 1 to 4 of the reference, and its observed
// order of convergence on case 2.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/solver/value_solver.hpp"
#include "tests/support/error_stats.hpp"
#include "tests/support/exact_solutions.hpp"
#include "tests/support/fixtures.hpp"

using namespace tideplan;
using namespace tideplan::test;

namespace {

// Case 2 of the reference table: 10 km square, r = 1, target R = 100 m at (8000, 5000),
// w(t) = (0.6 sin(2 pi t / 44712 s), 0.2), 12 h window every 10 min; error over departures in
// the first half of the window where t + V < 0.9 x 12 h.
ErrorStats tide_case(int n, int stride) {
  const TideUniform tide;
  const double h = 10000.0 / (n - 1);
  const FlowField flow = uniform_flow(n, n, h, every(300, 43200), [&](double t) {
    return std::pair{tide.w0 * std::sin(2 * M_PI * t / tide.period_s), tide.wy};
  });
  const TargetDisc target{8000, 5000, 100};
  const DepartureWindow w = DepartureWindow::from_duration(0, 43200, 600, 0);
  const ValueFunction V = solve_value_function(flow, target, 1.0, w, SolverSettings{});
  return measure(V, [&](std::size_t k, int i, int j) {
    const double t = V.departures[k];
    if (t > 21600) return -1.0;
    const double ex = exact_tide_uniform(tide, t, V.grid.x(i), V.grid.y(j), 8000, 5000, 100, 1.0, 43200 - t);
    return t + ex < 0.9 * 43200 ? ex : -1.0;
  }, stride);
}

}  // namespace

// Cases 1 and 4 share their bounds with the steady solver's tests (test_steady_solver.cpp).
constexpr double kCase1MeanRel = 0.002, kCase1MaxS = 60;
constexpr double kCase4MeanRel = 0.003, kCase4MaxS = 80;

TEST_CASE("case 1: uniform steady current, straight optimal paths") {
  const double wx = 0.5, wy = -0.3;
  const FlowField flow = uniform_flow(201, 201, 50, every(1800, 4 * 3600.0), [&](double) { return std::pair{wx, wy}; });
  const TargetDisc target{6000, 5000, 100};
  const DepartureWindow w = DepartureWindow::from_duration(0, 3600, 600, 3 * 3600);
  const ValueFunction V = solve_value_function(flow, target, 1.0, w, SolverSettings{});
  const ErrorStats e = measure(V, [&](std::size_t k, int i, int j) {
    const double ex = exact_uniform_steady(V.grid.x(i), V.grid.y(j), 6000, 5000, 100, 1.0, wx, wy);
    return V.departures[k] + ex < 0.9 * w.horizon_end ? ex : -1.0;
  });
  const BoundCheck b = check_lower_bound(V, target, std::hypot(wx, wy));
  INFO(e.str() << "; " << b.str());
  CHECK(e.count > 40000);
  CHECK(e.mean_rel < kCase1MeanRel);
  CHECK(e.max_abs_s < kCase1MaxS);
  CHECK(b.below_bound == 0);
  CHECK(b.nonzero_in_target == 0);
}

TEST_CASE("case 2: uniform tidal current, 201 x 201 x 73 (the reference table's grid)") {
  const ErrorStats e = tide_case(201, 2);
  INFO(e.str());
  CHECK(e.count > 100000);
  CHECK(e.mean_rel <= 0.001);  // reference solver: 5.8 %
  CHECK(e.max_abs_s <= 30);    // reference solver: 1098 s
}

TEST_CASE("case 2: V en route between the departures is as exact as at them, on the march's steps or between them") {
  // Paths read V between the departures from the en-route layers (core/departure_window.hpp):
  // at 200 s internal steps those are the march's own steps, at 150 s the blend of the two
  // steps around each.
  const TideUniform tide;
  const FlowField flow = uniform_flow(101, 101, 100, every(300, 43200), [&](double t) {
    return std::pair{tide.w0 * std::sin(2 * M_PI * t / tide.period_s), tide.wy};
  });
  const TargetDisc target{8000, 5000, 100};
  for (const double step : {200.0, 150.0}) {
    SolverSettings s;
    s.internal_step_s = step;
    const ValueFunction V = solve_value_function(flow, target, 1.0, DepartureWindow::from_duration(0, 43200, 600, 0), s);
    REQUIRE(V.en_route_times.size() == 72 * 2);  // two within each departure step, none after the last
    CHECK(V.en_route_times[0] == Approx(200));
    CHECK(V.en_route_times[1] == Approx(400));
    ValueFunction en_route = V;
    en_route.departures = V.en_route_times;
    en_route.seconds = V.en_route_seconds;
    auto exact = [&](const ValueFunction& of) {
      return [&](std::size_t k, int i, int j) {
        const double t = of.departures[k];
        if (t > 21600) return -1.0;
        const double ex = exact_tide_uniform(tide, t, of.grid.x(i), of.grid.y(j), 8000, 5000, 100, 1.0, 43200 - t);
        return t + ex < 0.9 * 43200 ? ex : -1.0;
      };
    };
    const ErrorStats at = measure(V, exact(V)), between = measure(en_route, exact(en_route));
    INFO("internal step " << step << " s: at the departures " << at.str() << "; en route " << between.str());
    CHECK(between.count > 1.9 * at.count);
    CHECK(between.mean_rel <= 1.05 * at.mean_rel);
    CHECK(between.max_abs_s <= at.max_abs_s + 1);
  }
}

TEST_CASE("case 2: V respects the physical bound at every node and layer, and is 0 in the disc") {
  const TideUniform tide;
  const FlowField flow = uniform_flow(101, 101, 100, every(300, 43200), [&](double t) {
    return std::pair{tide.w0 * std::sin(2 * M_PI * t / tide.period_s), tide.wy};
  });
  const TargetDisc target{8000, 5000, 100};
  const ValueFunction V = solve_value_function(flow, target, 1.0, DepartureWindow::from_duration(0, 43200, 600, 0),
                                               SolverSettings{});
  const BoundCheck b = check_lower_bound(V, target, std::hypot(tide.w0, tide.wy));
  INFO(b.str());
  CHECK(b.checked > 100000);
  CHECK(b.below_bound == 0);
  CHECK(b.nonzero_in_target == 0);
}

TEST_CASE("case 2: observed order of convergence >= 0.8 over two refinements") {
  const ErrorStats coarse = tide_case(51, 1), medium = tide_case(101, 1), fine = tide_case(201, 2);
  const double p1 = std::log2(coarse.mean_rel / medium.mean_rel);
  const double p2 = std::log2(medium.mean_rel / fine.mean_rel);
  INFO(coarse.str() << " | " << medium.str() << " | " << fine.str() << " | orders " << p1 << ", " << p2);
  CHECK(p1 >= 0.8);
  CHECK(p2 >= 0.8);
}

TEST_CASE("case 3: solid-body rotation, current stronger than the vehicle far from the centre") {
  // omega up to 4e-4 1/s: |v| = 2 m/s at 5 km, twice the vehicle's speed; no NaN, no blow-up.
  const int n = 101;
  const double h = 100;
  FlowField flow;
  flow.grid = {n, n, -5000, -5000, h, h};
  flow.times = every(600, 3 * 3600.0);
  const std::size_t N = flow.grid.size();
  for (double t : flow.times) {
    const double omega = 4e-4 * std::cos(2 * M_PI * t / 20000.0);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        flow.u_mps.push_back(static_cast<float>(-omega * flow.grid.y(j)));
        flow.v_mps.push_back(static_cast<float>(omega * flow.grid.x(i)));
      }
  }
  flow.obstacle.assign(N * flow.times.size(), 0);
  const TargetDisc target{0, 0, 100};
  const DepartureWindow w = DepartureWindow::from_duration(0, 3600, 600, 2 * 3600);
  const ValueFunction V = solve_value_function(flow, target, 1.0, w, SolverSettings{});
  for (float v : V.seconds) REQUIRE(std::isfinite(v));
  const ErrorStats e = measure(V, [&](std::size_t, int i, int j) {
    const double x = V.grid.x(i), y = V.grid.y(j);
    // Paths keep their distance to the centre or shrink it: inside 4.5 km they stay in the grid.
    return std::hypot(x, y) < 4500 ? exact_rotation(x, y, 100, 1.0) : -1.0;
  });
  const BoundCheck b = check_lower_bound(V, target, flow.max_speed_mps());
  INFO(e.str() << "; " << b.str());
  CHECK(b.below_bound == 0);
  CHECK(b.nonzero_in_target == 0);
  CHECK(e.count > 5000);
  CHECK(e.mean_rel < 0.005);  // dominated by cells next to the target, where V is small
  CHECK(e.max_abs_s < 30);
}

// The obstacle as its true boundary: the clearance is the exact distance to the circle.
FlowField disc_obstacle_flow(bool exact_boundary) {
  const int n = 201;
  FlowField flow = uniform_flow(n, n, 50, every(3600, 4 * 3600.0), [](double) { return std::pair{0.0, 0.0}; });
  const double ox = 5000, oy = 5000, rho = 1000;
  for (std::size_t k = 0; k < flow.times.size(); ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double d = std::hypot(flow.grid.x(i) - ox, flow.grid.y(j) - oy) - rho;
        if (exact_boundary) flow.clearance_m.push_back(static_cast<float>(d));
        if (d <= 0) flow.obstacle[flow.at(k, i, j)] = 1;
      }
  return flow;
}

ErrorStats disc_obstacle_errors(const ValueFunction& V) {
  return measure(V, [&](std::size_t, int i, int j) {
    const double x = V.grid.x(i), y = V.grid.y(j);
    if (std::hypot(x - 5000, y - 5000) < 1000 + 100) return -1.0;  // the obstacle's own cells and their edge
    return exact_disc_obstacle(x, y, 8000, 5000, 100, 1.0, 5000, 5000, 1000);
  });
}

TEST_CASE("case 4: no current, disc obstacle given by its true boundary") {
  const FlowField flow = disc_obstacle_flow(true);
  const TargetDisc target{8000, 5000, 100};
  const DepartureWindow w = DepartureWindow::from_duration(0, 0, 600, 4 * 3600);
  const ValueFunction V = solve_value_function(flow, target, 1.0, w, SolverSettings{});
  const ErrorStats e = disc_obstacle_errors(V);
  INFO(e.str());
  CHECK(e.count > 30000);
  CHECK(e.mean_rel < 0.001);
  CHECK(e.max_abs_s <= 30);
  // Behind the obstacle the exact answer is the way round, never the straight line through it.
  const int i = 40, j = 100;  // (2000, 5000) m
  CHECK(V.at(0, i, j) == Approx(exact_disc_obstacle(2000, 5000, 8000, 5000, 100, 1.0, 5000, 5000, 1000)).epsilon(0.005));
  CHECK(V.at(0, i, j) > (6000 - 100) * 1.02);
  const BoundCheck b = check_lower_bound(V, target, 0.0);
  INFO(b.str());
  CHECK(b.below_bound == 0);
  CHECK(b.nonzero_in_target == 0);
}

TEST_CASE("case 4: the same obstacle known only as node flags") {
  // Without a clearance the boundary lies halfway between obstacle and water nodes, on
  // average a quarter cell outside the circle: paths round it are a little long (safe side).
  const FlowField flow = disc_obstacle_flow(false);
  const DepartureWindow w = DepartureWindow::from_duration(0, 0, 600, 4 * 3600);
  const ValueFunction V = solve_value_function(flow, TargetDisc{8000, 5000, 100}, 1.0, w, SolverSettings{});
  const ErrorStats e = disc_obstacle_errors(V);
  INFO(e.str());
  CHECK(e.mean_rel < kCase4MeanRel);
  CHECK(e.max_abs_s < kCase4MaxS);
}

TEST_CASE("the target cannot be reached after the horizon: V = M there, finite and local") {
  const FlowField flow = uniform_flow(51, 51, 200, every(600, 7200), [](double) { return std::pair{0.0, 0.0}; });
  // (cells at 200 m: the corner's path runs along the diagonal, the hardest direction)
  const TargetDisc target{5000, 5000, 100};
  const DepartureWindow w = DepartureWindow::from_duration(0, 3600, 600, 3600);
  SolverSettings s;
  const ValueFunction V = solve_value_function(flow, target, 1.0, w, s);
  // At the last departure only 1 h remains: 3.6 km reachable, the corners (7 km) are not.
  const std::size_t last = V.departures.size() - 1;
  CHECK_FALSE(V.reachable(V.at(last, 0, 0)));
  CHECK(V.at(last, 0, 0) == Approx(V.unreachable_s));
  CHECK(V.unreachable_s > 7200);
  CHECK(V.at(last, 25, 10) == Approx(2900).margin(30));  // 3000 m from the centre
  // At the first departure (2 h left) the corner is reachable: exact 6971 s.
  CHECK(V.at(0, 0, 0) == Approx(std::hypot(5000, 5000) - 100).margin(60));
  // and the edge of the reachable set is where the exact one is, within two cells.
  for (std::size_t k = 0; k < V.departures.size(); ++k) {
    const double left = w.horizon_end - V.departures[k];
    int i = 25;
    while (i < 50 && V.reachable(V.at(k, i + 1, 25))) ++i;
    CHECK(std::fabs((i - 25) * 200.0 - std::min(left + 100, 5000.0)) <= 400);
  }
}

TEST_CASE("a target smaller than a cell and holding no node is still reached") {
  const FlowField flow = uniform_flow(34, 34, 300, every(600, 7200), [](double) { return std::pair{0.2, 0.0}; });
  const TargetDisc target{5050, 4950, 100};  // between nodes: no node within 100 m
  const DepartureWindow w = DepartureWindow::from_duration(0, 3600, 600, 3600);
  const ValueFunction V = solve_value_function(flow, target, 1.0, w, SolverSettings{});
  // 2 km west of the target, with the current: (d - R) / (r + w).
  const int i = static_cast<int>(std::lround(3050 / 300.0)), j = static_cast<int>(std::lround(4950 / 300.0));
  const double x = V.grid.x(i), y = V.grid.y(j);
  const double exact = exact_uniform_steady(x, y, 5050, 4950, 100, 1.0, 0.2, 0.0);
  CHECK(V.reachable(V.at(0, i, j)));
  CHECK(V.at(0, i, j) == Approx(exact).epsilon(0.03));
}
