// The flown approaches next to the target (core/solver/target_approach.hpp) against exact
// answers: a uniform steady current stronger than the vehicle, where V is finite only in the
// downstream cone of ground tracks into the disc and jumps to "unreachable" at its edge (the
// cliff the approaches are for), and a weaker one, where the march is accurate and the
// approaches must not be flown at all.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/solver/target_approach.hpp"
#include "core/solver/value_solver.hpp"
#include "tests/support/exact_solutions.hpp"
#include "tests/support/fixtures.hpp"

using namespace tideplan;
using namespace tideplan::test;

namespace {

struct NearDisc {
  double worst_above = 0, worst_below = 0;  // relative to the exact time
  int compared = 0;
};

// V at the first departure against the exact straight-path time, at the nodes within 500 m of
// the disc's edge that can arrive well before the horizon.
NearDisc compare_near_disc(const ValueFunction& V, const TargetDisc& disc, double r, double wx, double wy) {
  NearDisc out;
  for (int j = 0; j < V.grid.ny; ++j)
    for (int i = 0; i < V.grid.nx; ++i) {
      const double x = V.grid.x(i), y = V.grid.y(j), gap = disc.distance_to_centre(x, y) - disc.radius_m;
      if (gap <= 0 || gap > 500) continue;
      const double T = exact_uniform_steady(x, y, disc.x_m, disc.y_m, disc.radius_m, r, wx, wy);
      if (!(T > 30 && T < 3600)) continue;  // outside the cone (NaN), or next to the edge
      const double v = V.at(0, i, j);
      REQUIRE(V.reachable(v));
      out.worst_above = std::max(out.worst_above, (v - T) / T);
      out.worst_below = std::min(out.worst_below, (v - T) / T);
      ++out.compared;
    }
  return out;
}

}  // namespace

TEST_CASE("flown approaches: in a current 1.3 times the vehicle's speed, V next to the disc is the exact time") {
  const double r = 1.0, wx = 1.3, wy = 0.0;
  const FlowField flow = uniform_flow(101, 101, 100, every(1800, 8 * 3600.0), [&](double) { return std::pair{wx, wy}; });
  const TargetDisc disc{6000, 5000, 150};
  const DepartureWindow w = DepartureWindow::from_duration(0, 3600, 600, 6 * 3600);
  SolverSettings march;
  march.approach_reach_m = 0;
  const NearDisc without = compare_near_disc(solve_value_function(flow, disc, r, w, march), disc, r, wx, wy);
  // With the finer grid next to the target (core/solver/target_refinement.hpp), whose cubic
  // values once undershot the cone's edge by 10.6 % here.
  SolveReport rep;
  const NearDisc with =
      compare_near_disc(solve_value_function(flow, disc, r, w, SolverSettings{}, {}, &rep), disc, r, wx, wy);
  REQUIRE(rep.refined_nodes > 0);
  INFO("march alone: " << without.compared << " nodes, " << 100 * without.worst_below << " .. +"
                       << 100 * without.worst_above << " %; with the approaches: " << 100 * with.worst_below << " .. +"
                       << 100 * with.worst_above << " %");
  REQUIRE(with.compared >= 20);
  // Each approach is a path flown in the current, so V cannot fall below the exact time by more
  // than the midpoint rule's error on a straight path (none in a uniform current).
  CHECK(with.worst_below > -0.005);
  CHECK(with.worst_above < 0.01);
  CHECK(with.worst_above < without.worst_above);
}

TEST_CASE("flown approaches: in a current below 0.8 times the vehicle's speed none is flown, V is the march's") {
  const double r = 1.0, wx = 0.4, wy = -0.2;
  const FlowField flow = uniform_flow(101, 101, 100, every(1800, 8 * 3600.0), [&](double) { return std::pair{wx, wy}; });
  const TargetDisc disc{6000, 5000, 150};
  const DepartureWindow w = DepartureWindow::from_duration(0, 3600, 600, 6 * 3600);
  const TargetApproach approach(flow, disc, r, nullptr);
  CHECK_FALSE(approach.strong_current(0, 8 * 3600.0));
  SolverSettings march;
  march.approach_reach_m = 0;
  const ValueFunction a = solve_value_function(flow, disc, r, w, march);
  const ValueFunction b = solve_value_function(flow, disc, r, w, SolverSettings{});
  CHECK(a.seconds == b.seconds);
}

TEST_CASE("flown approaches: the path of the best law arrives when best_cost says, and never runs aground") {
  const double r = 1.0, wx = 1.3, wy = 0.0;
  // Land: a strip y >= 6000 m (node flags), the disc 550 m below it.
  FlowField flow = uniform_flow(101, 101, 100, every(1800, 8 * 3600.0), [&](double) { return std::pair{wx, wy}; });
  for (std::size_t k = 0; k < flow.times.size(); ++k)
    for (int j = 0; j < flow.grid.ny; ++j)
      for (int i = 0; i < flow.grid.nx; ++i) flow.obstacle[flow.at(k, i, j)] = flow.grid.y(j) >= 6000;
  const TargetDisc disc{6000, 5300, 150};
  const TargetApproach approach(flow, disc, r, nullptr);
  const CurrentSampler sampler(flow);
  for (const auto& [x, y] : {std::pair{5500.0, 5300.0}, std::pair{5600.0, 5600.0}, std::pair{5700.0, 5000.0}}) {
    ApproachLaw law;
    const double cost = approach.best_cost(0, x, y, 1e9, 3600, {}, true, &law);
    const double T = exact_uniform_steady(x, y, disc.x_m, disc.y_m, disc.radius_m, r, wx, wy);
    INFO("from (" << x << ", " << y << "): best law " << cost << " s, exact " << T << " s");
    REQUIRE(law.known);
    CHECK(std::fabs(cost - T) <= 0.005 * T + 1);
    std::vector<ApproachPoint> path;
    REQUIRE(approach.path_of(0, x, y, law, cost + 1, path));
    CHECK(std::fabs(path.back().t - cost) < 1e-6);
    CHECK(disc.distance_to_centre(path.back().x, path.back().y) <= disc.radius_m + 1e-6);
    for (const ApproachPoint& q : path) CHECK_FALSE(sampler.blocked(q.t, q.x, q.y));
    // The same law handing over halfway (a path flies it to the later layer's time, then on
    // from there): the flight stops at that time, where the whole flight was then, and says so.
    ApproachLaw handing = law;
    handing.hands_over = true;
    handing.handover_t = 0.5 * cost;
    std::vector<ApproachPoint> half;
    bool handed_over = false;
    REQUIRE(approach.path_of(0, x, y, handing, INFINITY, half, &handed_over));
    CHECK(handed_over);
    CHECK(half.back().t == handing.handover_t);
    std::size_t k = 0;
    while (k + 1 < path.size() && path[k + 1].t <= handing.handover_t) ++k;
    const double f = (handing.handover_t - path[k].t) / (path[k + 1].t - path[k].t);
    CHECK(half.back().x == Approx(path[k].x + f * (path[k + 1].x - path[k].x)).margin(1e-6));
    CHECK(half.back().y == Approx(path[k].y + f * (path[k + 1].y - path[k].y)).margin(1e-6));
    // Handing over after the entry: the flight enters the disc as before, and says it did.
    handing.handover_t = cost + 600;
    half.clear();
    REQUIRE(approach.path_of(0, x, y, handing, INFINITY, half, &handed_over));
    CHECK_FALSE(handed_over);
    CHECK(std::fabs(half.back().t - cost) < 1e-6);
  }
}
