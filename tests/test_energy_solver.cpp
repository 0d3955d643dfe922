// The vehicle choosing its speed (core/running_cost.hpp): the march's least cost against exact
// case E (tests/support/exact_solutions.hpp) for several weights of time against energy, with a
// current against some paths that the slow speeds cannot stem; and with every speed at one unit
// per second, the minimum-time V.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/solver/value_solver.hpp"
#include "planners/energy_trajectory.hpp"
#include "planners/lookahead_path.hpp"
#include "tests/support/error_stats.hpp"
#include "tests/support/exact_solutions.hpp"
#include "tests/support/fixtures.hpp"

using namespace tideplan;
using namespace tideplan::test;

namespace {

// 10 km square at 100 m, target R = 100 m at (6000, 5000), steady current (wx, wy); departures
// over 2 h, a 10 h margin, so that no least-cost path (the slowest at 0.3 m/s over ground) meets
// the horizon from within 4 km of the disc.
struct Case {
  double wx, wy;
  FlowField flow;
  TargetDisc target{6000, 5000, 100};
  DepartureWindow window = DepartureWindow::from_duration(0, 7200, 1800, 10 * 3600);
  Case(double wx_, double wy_)
      : wx(wx_), wy(wy_), flow(uniform_flow(101, 101, 100, every(3600, 12 * 3600.0), [&](double) {
          return std::pair{wx_, wy_};
        })) {}
};

struct Comparison {
  ErrorStats e;
  double below_one_speed = 0;  // largest share by which the exact cost is below one speed's
};

Comparison compare(const Case& c, const ValueFunction& V, const RunningCost& cost) {
  Comparison out;
  out.e = measure(V, [&](std::size_t, int i, int j) {
    const double x = V.grid.x(i), y = V.grid.y(j);
    if (std::hypot(x - c.target.x_m, y - c.target.y_m) > 4000) return -1.0;
    const double ex = exact_energy_uniform(x, y, c.target.x_m, c.target.y_m, c.target.radius_m, c.wx, c.wy,
                                           cost.speeds_mps, cost.rates);
    const double one = exact_energy_one_speed(x, y, c.target.x_m, c.target.y_m, c.target.radius_m, c.wx, c.wy,
                                              cost.speeds_mps, cost.rates);
    if (ex > 0) out.below_one_speed = std::max(out.below_one_speed, std::isfinite(one) ? (one - ex) / ex : 1.0);
    return ex;
  }, 3);
  return out;
}

}  // namespace

TEST_CASE("energy: least cost in a uniform current against the exact cost, for several time weights",
          "[energy][exact]") {
  const Case c(0.25, -0.1);
  const PowerModel power;  // 15 W hotel, 30 W at 1.4 m/s, cubic
  for (double weight : {0.0, 20.0, 200.0}) {
    const RunningCost cost = RunningCost::energy(power, 0.5, 1.2, 8, weight);
    const ValueFunction V = solve_value_function(c.flow, c.target, cost, c.window, SolverSettings{});
    const Comparison m = compare(c, V, cost);
    const BoundCheck b = check_lower_bound(V, c.target, 0);  // V = 0 inside the disc
    INFO("time weight " << weight << " J/s: " << m.e.str() << " (J); exact up to "
                        << 100 * m.below_one_speed << " % below the best single speed");
    std::printf("energy, time weight %5.0f J/s: %s (J); switching speeds saves up to %.2f %%\n", weight,
                m.e.str().c_str(), 100 * m.below_one_speed);
    CHECK(V.cost.unit == "J");
    CHECK(V.chooses_speed());
    CHECK(m.e.count > 1000);
    CHECK(m.e.mean_rel < 0.004);
    CHECK(m.e.max_abs_s < 0.03 * 45 * 4000 / 0.9);  // J: 3 % of the cost of the longest path
    CHECK(b.nonzero_in_target == 0);
  }
}

TEST_CASE("energy: a current the slow speeds cannot stem", "[energy][exact]") {
  // 0.6 m/s towards -x: from the east of the target the speeds up to 0.6 m/s make no headway;
  // from the west they ride the current.
  const Case c(-0.6, 0.0);
  const RunningCost cost = RunningCost::energy(PowerModel{}, 0.4, 1.2, 8, 5.0);
  const ValueFunction V = solve_value_function(c.flow, c.target, cost, c.window, SolverSettings{});
  const Comparison m = compare(c, V, cost);
  INFO(m.e.str());
  std::printf("energy, adverse current 0.6 m/s: %s (J)\n", m.e.str().c_str());
  CHECK(m.e.count > 1000);
  CHECK(m.e.mean_rel < 0.006);
  // Upstream, 3 km east of the disc: only the fast speeds arrive, the cost is theirs.
  const int i = static_cast<int>(std::lround(9000 / 100.0)), j = 50;
  const double upstream = exact_energy_uniform(9000, 5000, 6000, 5000, 100, -0.6, 0, cost.speeds_mps, cost.rates);
  INFO("upstream: V " << V.at(0, i, j) << " J, exact " << upstream << " J");
  CHECK(std::fabs(V.at(0, i, j) - upstream) < 0.01 * upstream);
}

TEST_CASE("energy: every speed at one unit per second is the minimum-time problem", "[energy]") {
  const Case c(0.3, 0.2);
  const ValueFunction T = solve_value_function(c.flow, c.target, 1.0, c.window, SolverSettings{});
  const RunningCost same{{1.0}, {1.0}, "s"};
  const ValueFunction S = solve_value_function(c.flow, c.target, same, c.window, SolverSettings{});
  CHECK(S.seconds == T.seconds);  // the same solve, bit for bit
  // Slower speeds at the same rate never pay: the speed-choosing march gives the same times.
  const RunningCost choice{{0.4, 0.6, 0.8, 1.0}, {1.0, 1.0, 1.0, 1.0}, "s"};
  const ValueFunction C = solve_value_function(c.flow, c.target, choice, c.window, SolverSettings{});
  REQUIRE(C.seconds.size() == T.seconds.size());
  double worst = 0;
  for (std::size_t p = 0; p < T.seconds.size(); ++p)
    if (T.reachable(T.seconds[p])) worst = std::max(worst, std::fabs(double(C.seconds[p]) - T.seconds[p]));
  INFO("largest difference " << worst << " s");
  CHECK(worst < 1e-3);
}

TEST_CASE("energy: running costs that are no costs are refused", "[energy][errors]") {
  const Case c(0.0, 0.0);
  auto solve = [&](const RunningCost& cost) { solve_value_function(c.flow, c.target, cost, c.window, SolverSettings{}); };
  CHECK_THROWS_WITH(solve({{1.0, 0.5}, {2.0, 1.0}, "J"}), Catch::Contains("ascending"));
  CHECK_THROWS_WITH(solve({{0.5, 1.0}, {2.0, 1.0}, "J"}), Catch::Contains("do not decrease"));
  CHECK_THROWS_WITH(solve({{0.5, 1.0}, {1.0}, "J"}), Catch::Contains("one cost rate per candidate speed"));
  CHECK_THROWS_WITH(RunningCost::energy(PowerModel{}, 0.0, 1.0, 4, 0), Catch::Contains("speed range"));
  SolverSettings hold;
  hold.terminal = TerminalCondition::hold_last;
  CHECK_THROWS_WITH(solve_value_function(c.flow, c.target, RunningCost::energy(PowerModel{}, 0.5, 1.0, 4, 0), c.window, hold),
                    Catch::Contains("unreachable"));
}

TEST_CASE("energy: paths steered by E use the energy E predicts", "[energy][trajectory]") {
  const Case c(0.25, -0.1);
  const RunningCost cost = RunningCost::energy(PowerModel{}, 0.5, 1.2, 8, 0.0);
  const ValueFunction E = solve_value_function(c.flow, c.target, cost, c.window, SolverSettings{});
  const CurrentSampler current(c.flow);
  const ValueSampler sampler(E, &current);
  int n = 0;
  double worst = 0, worst_exact = 0;
  for (double t0 : {0.0, 3600.0})
    for (auto [x, y] : {std::pair{2500.0, 5000.0}, {6000.0, 1500.0}, {9000.0, 8000.0}, {3000.0, 8500.0}, {7300.0, 5400.0}}) {
      const EnergyPath p = least_energy_path(sampler, current, c.target, t0, x, y);
      const double exact = exact_energy_uniform(x, y, 6000, 5000, 100, c.wx, c.wy, cost.speeds_mps, cost.rates);
      INFO("from (" << x << ", " << y << ") at " << t0 << " s: used " << p.energy_used_j << " J, E " << p.expected_energy_j
                    << " J, exact " << exact << " J");
      REQUIRE(p.path.status == TrajectoryStatus::reached);
      CHECK(std::fabs(p.energy_used_j - p.expected_energy_j) <= 0.01 * p.expected_energy_j);
      CHECK(p.energy_used_j >= 0.995 * exact);  // no path beats the exact least energy
      worst = std::max(worst, std::fabs(p.energy_used_j - p.expected_energy_j) / p.expected_energy_j);
      worst_exact = std::max(worst_exact, (p.energy_used_j - exact) / exact);
      // The schedule a vehicle follows: a speed through the water at every point, the energy
      // used rising to the total.
      REQUIRE(p.path.points.size() >= 2);
      CHECK(p.path.points.back().energy_used_j == Approx(p.energy_used_j));
      for (const TrajectoryPoint& q : p.path.points) CHECK(q.speed_through_water_mps >= 0.5 - 1e-9);
      ++n;
    }
  CHECK(n == 10);
  std::printf("energy paths: used within %.2f %% of E, at most %.2f %% above the exact least energy\n", 100 * worst,
              100 * worst_exact);
}

TEST_CASE("energy: the look-ahead path on E uses the energy E predicts, at the candidate speeds",
          "[energy][trajectory]") {
  // planners/lookahead_path.hpp with E's running cost: heading and speed on a receding horizon.
  const Case c(0.25, -0.1);
  const RunningCost cost = RunningCost::energy(PowerModel{}, 0.5, 1.2, 8, 0.0);
  const ValueFunction E = solve_value_function(c.flow, c.target, cost, c.window, SolverSettings{});
  const CurrentSampler current(c.flow);
  const ValueSampler sampler(E, &current);
  double worst = 0;
  for (auto [x, y] : {std::pair{2500.0, 5000.0}, {6000.0, 1500.0}, {9000.0, 8000.0}, {7300.0, 5400.0}}) {
    const Trajectory p = lookahead_path(sampler, current, c.target, 0, x, y, cost, E.horizon_end);
    const double exact = exact_energy_uniform(x, y, 6000, 5000, 100, c.wx, c.wy, cost.speeds_mps, cost.rates);
    REQUIRE(p.status == TrajectoryStatus::reached);
    REQUIRE(p.points.size() >= 2);
    const double used = p.points.back().energy_used_j, predicted = *sampler.value(0, x, y);
    INFO("from (" << x << ", " << y << "): used " << used << " J, E " << predicted << " J, exact " << exact << " J");
    CHECK(std::fabs(used - predicted) <= 0.01 * predicted);
    CHECK(used >= 0.995 * exact);
    worst = std::max(worst, std::fabs(used - predicted) / predicted);
    // The schedule: each point at a candidate speed, the energy used rising by that speed's rate.
    for (std::size_t k = 0; k < p.points.size(); ++k) {
      const TrajectoryPoint& q = p.points[k];
      const auto s = std::find_if(cost.speeds_mps.begin(), cost.speeds_mps.end(),
                                  [&](double v) { return v == q.speed_through_water_mps; });
      REQUIRE(s != cost.speeds_mps.end());
      if (k + 1 < p.points.size()) {
        const double rate = cost.rates[s - cost.speeds_mps.begin()];
        CHECK(p.points[k + 1].energy_used_j - q.energy_used_j ==
              Approx(rate * (p.points[k + 1].time - q.time)).epsilon(1e-9));
      }
    }
  }
  std::printf("look-ahead paths on E: used within %.2f %% of E\n", 100 * worst);
}
