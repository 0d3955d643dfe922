// Targets with a value (core/solver/value_solver.hpp, TargetValue): V = g(arrival) on the disc.
// Exact answers in a uniform steady current, where every optimal path is straight and the
// earliest arrival is best whenever g grows slower than time runs back (g' > -1).
#include <catch2/catch.hpp>

#include <cmath>

#include "core/solver/stage_target_value.hpp"
#include "core/solver/value_solver.hpp"
#include "tests/support/error_stats.hpp"
#include "tests/support/exact_solutions.hpp"
#include "tests/support/fixtures.hpp"

using namespace tideplan;
using namespace tideplan::test;

namespace {

constexpr double kWx = 0.4, kWy = -0.2;  // m/s, steady and uniform

FlowField steady_flow() {
  return uniform_flow(101, 101, 100, every(1800, 8 * 3600.0), [](double) { return std::pair{kWx, kWy}; });
}

}  // namespace

TEST_CASE("a target value g(t) = a + b t adds to V exactly as it should, for g rising and falling") {
  const FlowField flow = steady_flow();
  const TargetDisc target{6000, 5000, 150};
  const DepartureWindow w = DepartureWindow::from_duration(0, 3600, 600, 6 * 3600);
  // The march alone: the flown approaches next to the disc (core/solver/target_approach.hpp)
  // search a family of paths whose pruning and hand-over rule see costs, not times, so they
  // need not land on the same path under the affine map below; they are checked against the
  // exact answer after the loop.
  SolverSettings march;
  march.approach_reach_m = 0;
  const ValueFunction V0 = solve_value_function(flow, target, 1.0, w, march);
  // g stays positive over the whole horizon: V is a time to go, never negative.
  for (const auto& [a, b] : {std::pair{1800.0, 0.5}, std::pair{12000.0, -0.5}}) {
    const TargetValue g = [&](UtcSeconds t) { return a + b * t; };
    const ValueFunction Vg = solve_value_function(flow, target, 1.0, w, march, {}, nullptr, g);
    // The scheme is the same with costs transformed: arriving at t + T costs (1 + b) T + a + b t,
    // minimised by the same steps, and interpolation commutes with an affine map of the values;
    // only the heading search, which compares float values of a larger size, rounds apart.
    std::size_t compared = 0, exact_checked = 0;
    double worst_scheme = 0, sum_scheme = 0, worst_exact_rel = 0;
    for (std::size_t k = 0; k < Vg.departures.size(); ++k)
      for (int j = 0; j < Vg.grid.ny; j += 2)
        for (int i = 0; i < Vg.grid.nx; i += 2) {
          const double t = Vg.departures[k], v0 = V0.at(k, i, j), vg = Vg.at(k, i, j);
          if (!V0.reachable(v0)) continue;
          const double want = target.contains(Vg.grid.x(i), Vg.grid.y(j)) ? a + b * t : (1 + b) * v0 + a + b * t;
          if (t + (1 + std::fabs(b)) * v0 + a > 0.9 * w.horizon_end) continue;  // clear of the horizon
          REQUIRE(Vg.reachable(vg));
          worst_scheme = std::max(worst_scheme, std::fabs(vg - want) / (1 + want));
          sum_scheme += std::fabs(vg - want) / (1 + want);
          ++compared;
          const double T = exact_uniform_steady(Vg.grid.x(i), Vg.grid.y(j), 6000, 5000, 150, 1.0, kWx, kWy);
          if (T > 500) {
            worst_exact_rel = std::max(worst_exact_rel, std::fabs(vg - ((1 + b) * T + a + b * t)) / ((1 + b) * T + a));
            ++exact_checked;
          }
        }
    INFO("b = " << b << ": " << compared << " nodes, scheme difference " << sum_scheme / compared << " mean, "
                << worst_scheme << " worst (relative), worst error against the exact answer " << worst_exact_rel);
    CHECK(compared > 10000);
    CHECK(exact_checked > 8000);
    CHECK(sum_scheme / compared < 3e-5);
    CHECK(worst_scheme < 5e-4);
    CHECK(worst_exact_rel < 0.01);    // the single leg's own error, scaled by (1 + b)
  }
  // With the flown approaches (the default), against the exact answer, nearest the disc too.
  for (const auto& [a, b] : {std::pair{1800.0, 0.5}, std::pair{12000.0, -0.5}}) {
    const TargetValue g = [&](UtcSeconds t) { return a + b * t; };
    const ValueFunction Vg = solve_value_function(flow, target, 1.0, w, SolverSettings{}, {}, nullptr, g);
    double worst = 0, worst_near = 0;
    std::size_t near = 0;
    for (std::size_t k = 0; k < Vg.departures.size(); ++k)
      for (int j = 0; j < Vg.grid.ny; j += 2)
        for (int i = 0; i < Vg.grid.nx; i += 2) {
          const double t = Vg.departures[k], x = Vg.grid.x(i), y = Vg.grid.y(j);
          const double T = exact_uniform_steady(x, y, 6000, 5000, 150, 1.0, kWx, kWy);
          if (T < 60 || t + (1 + std::fabs(b)) * T + a > 0.9 * w.horizon_end) continue;
          const double want = (1 + b) * T + a + b * t, rel = std::fabs(Vg.at(k, i, j) - want) / ((1 + b) * T + a);
          worst = std::max(worst, rel);
          if (target.distance_to_centre(x, y) < target.radius_m + 500) worst_near = std::max(worst_near, rel), ++near;
        }
    INFO("b = " << b << ": worst error against the exact answer " << worst << ", within 500 m of the disc "
                << worst_near << " (" << near << " node-departures)");
    CHECK(near > 100);
    CHECK(worst < 0.01);
  }
}

TEST_CASE("a two-stage mission: leg to the site, survey, leg to recovery, solved backwards, is the sum of the exact legs") {
  const FlowField flow = steady_flow();
  const TargetDisc recovery{8500, 8000, 150}, site{5000, 4000, 150};
  const double survey = 2400;
  // The recovery leg leaves the site at any time the first leg may arrive: its window spans
  // the whole mission.
  const DepartureWindow w2 = DepartureWindow::from_duration(0, 6 * 3600, 600, 1.5 * 3600);
  const ValueFunction V2 = solve_value_function(flow, recovery, 1.0, w2, SolverSettings{});
  const TargetValue g = stage_target_value(V2, site.x_m, site.y_m, survey, false);
  const DepartureWindow w1 = DepartureWindow::from_duration(0, 3600, 600, 6.5 * 3600);
  const ValueFunction V1 = solve_value_function(flow, site, 1.0, w1, SolverSettings{}, {}, nullptr, g);

  const double leg2 = exact_uniform_steady(site.x_m, site.y_m, recovery.x_m, recovery.y_m, recovery.radius_m, 1.0, kWx, kWy);
  std::size_t checked = 0;
  double sum_rel = 0, worst = 0;
  for (std::size_t k = 0; k < V1.departures.size(); ++k)
    for (int j = 0; j < V1.grid.ny; j += 3)
      for (int i = 0; i < V1.grid.nx; i += 3) {
        const double x = V1.grid.x(i), y = V1.grid.y(j);
        const double leg1 = site.contains(x, y) ? 0 : exact_uniform_steady(x, y, site.x_m, site.y_m, site.radius_m, 1.0, kWx, kWy);
        const double total = leg1 + survey + leg2;
        if (V1.departures[k] + total > 0.9 * w1.horizon_end) continue;
        const double v = V1.at(k, i, j);
        REQUIRE(V1.reachable(v));
        sum_rel += std::fabs(v - total) / total;
        worst = std::max(worst, std::fabs(v - total));
        ++checked;
      }
  INFO(checked << " nodes; mean relative error " << sum_rel / checked << ", max " << worst << " s; leg 2 " << leg2 << " s");
  CHECK(checked > 3000);
  CHECK(sum_rel / checked < 0.002);
  CHECK(worst < 40);

  // With a recovery deadline the mission cannot meet, V is unreachable everywhere.
  const DepartureWindow late = DepartureWindow::from_duration(0, 3600, 600, survey + leg2 - 600 - 3600);
  const ValueFunction none = solve_value_function(flow, site, 1.0, late, SolverSettings{}, {}, nullptr, g);
  std::size_t reachable = 0;
  for (float v : none.seconds) reachable += none.reachable(v);
  CHECK(reachable == 0);
}

TEST_CASE("a stage value with waiting is never more than without, and waits out an unreachable spell") {
  ValueFunction next;
  next.grid = {3, 3, 0.0, 0.0, 100.0, 100.0};
  next.departures = {0, 600, 1200, 1800};
  next.unreachable_s = 1e5;
  next.horizon_end = 1800;
  // At the site V_next is 5000 s, then unreachable (a tidal gate shut), then 1000 s.
  const float layer[4] = {5000, 1e5, 1000, 1000};
  next.seconds.resize(4 * 9);
  for (int k = 0; k < 4; ++k)
    for (int p = 0; p < 9; ++p) next.seconds[k * 9 + p] = layer[k];
  const TargetValue strict = stage_target_value(next, 100, 100, 300, false);
  const TargetValue patient = stage_target_value(next, 100, 100, 300, true);
  CHECK(strict(-300) == Approx(300 + 5000));
  CHECK(strict(300) == 1e5);                        // leaves into the unreachable spell
  CHECK(patient(300) == Approx(300 + 600 + 1000));  // waits 600 s for the gate to open
  CHECK(patient(-300) == Approx(300 + 1200 + 1000));
  CHECK(strict(1600) == 1e5);                       // after the next stage's last departure
  CHECK(patient(900) == Approx(300 + 1000));
}

TEST_CASE("leaving on the next stage's last reachable departure is a way on, whatever follows it") {
  ValueFunction next;
  next.grid = {3, 3, 0.0, 0.0, 100.0, 100.0};
  next.departures = {0, 600, 1200, 1800};
  next.unreachable_s = 1e5;
  next.horizon_end = 1800;
  const float layer[4] = {5000, 1000, 1e5, 1e5};  // the way on closes after 600 s
  next.seconds.resize(4 * 9);
  for (int k = 0; k < 4; ++k)
    for (int p = 0; p < 9; ++p) next.seconds[k * 9 + p] = layer[k];
  const TargetValue g = stage_target_value(next, 100, 100, 300, false);
  CHECK(g(300) == Approx(300 + 1000));  // leaves at 600 s, on the layer itself
  CHECK(g(300.5) == 1e5);               // half a second later: no way on
  CHECK(g(0) == Approx(300 + 0.5 * (5000 + 1000)));
}
