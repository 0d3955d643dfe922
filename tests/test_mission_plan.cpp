// The plan of a multi-stage mission (planners/mission_plan.hpp): in a uniform steady current
// each leg is the exact straight leg and the total is V; in the tidal current of exact case 2
// with a recovery window the plans end inside the window, at the time V promised.
#include <catch2/catch.hpp>

#include <cmath>

#include "planners/mission_plan.hpp"
#include "tests/support/exact_solutions.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/mission_fixtures.hpp"

using namespace tideplan;
using namespace tideplan::test;

TEST_CASE("in a uniform steady current a mission plan's legs are the exact legs, and its total is V") {
  const double wx = 0.4, wy = -0.2;
  const FlowField flow = uniform_flow(101, 101, 100, every(1800, 8 * 3600.0), [=](double) { return std::pair{wx, wy}; });
  Mission m;
  m.sites.push_back({{5000, 4000, 150}, 2400, false, {}});
  m.recovery = {8500, 8000, 150};
  const DepartureWindow launch = DepartureWindow::from_duration(0, 3600, 600, 6.5 * 3600);
  const std::vector<ValueFunction> V = solve_mission(flow, m, 1.0, launch, SolverSettings{});
  const CurrentSampler current(flow);
  const std::vector<ValueSampler> stages(V.begin(), V.end());
  const double leg2 = exact_uniform_steady(5000, 4000, 8500, 8000, 150, 1.0, wx, wy);
  int planned = 0;
  for (const auto& [x, y] : {std::pair{1500.0, 1500.0}, {1000.0, 8000.0}, {9000.0, 1000.0}, {6000.0, 9000.0}}) {
    const MissionPlan p = plan_mission(stages, m, current, 600, x, y);
    const double leg1 = exact_uniform_steady(x, y, 5000, 4000, 150, 1.0, wx, wy);
    INFO("from (" << x << ", " << y << "): legs " << p.legs[0].path.travel_time_s() << " s and "
                  << (p.legs.size() > 1 ? p.legs[1].path.travel_time_s() : -1) << " s, exact " << leg1 << " s and " << leg2
                  << " s; total " << p.total_s() << " s, V " << p.expected_s << " s");
    REQUIRE(p.status == TrajectoryStatus::reached);
    REQUIRE(p.legs.size() == 2);
    CHECK(p.legs[0].path.travel_time_s() == Approx(leg1).epsilon(0.01));
    CHECK(p.legs[0].wait_s == 0);
    CHECK(p.legs[0].survey_end - p.legs[0].survey_start == Approx(2400));
    CHECK(p.legs[1].path.departure == Approx(p.legs[0].survey_end));
    CHECK(p.legs[1].path.travel_time_s() == Approx(leg2).epsilon(0.01));
    CHECK(p.total_s() == Approx(leg1 + 2400 + leg2).epsilon(0.01));
    CHECK(p.total_s() == Approx(p.expected_s).epsilon(0.01));
    ++planned;
  }
  CHECK(planned == 4);
}

TEST_CASE("in a tidal current the mission plans end inside the recovery window, when V said") {
  const TideUniform tide;
  const FlowField flow = uniform_flow(101, 101, 100, every(300, 12 * 3600.0), [&](double t) {
    return std::pair{tide.w0 * std::sin(2 * M_PI * t / tide.period_s), tide.wy};
  });
  const Mission m = two_survey_mission();
  const DepartureWindow launch = DepartureWindow::from_duration(0, 3 * 3600, 600, 6 * 3600);
  const std::vector<ValueFunction> V = solve_mission(flow, m, 1.0, launch, SolverSettings{});
  const CurrentSampler current(flow);
  const std::vector<ValueSampler> stages(V.begin(), V.end());
  // Both sites allow waiting: with the fastest legs the plan arrives at them no later than on
  // the stages' paths, for the same total.
  const std::vector<ValueFunction> legs = solve_greedy_legs(flow, m, 1.0, launch, SolverSettings{});
  const std::vector<ValueSampler> fastest(legs.begin(), legs.end());
  int reached = 0, tried = 0, waited = 0, beyond_1pc = 0;
  double worst = 0, worst_fastest = 0;
  // Launches inside the grid: from its edge the optimal path of the open-water problem leaves
  // the modelled area, which the solver's V (the area's problem) does not know.
  const std::size_t hourly = static_cast<std::size_t>(std::lround(3600 / (V[0].departures[1] - V[0].departures[0])));
  for (std::size_t k = 0; k < V[0].departures.size(); k += hourly)
    for (int j = 10; j < 100; j += 20)
      for (int i = 10; i < 100; i += 20) {
        if (!V[0].reachable(V[0].at(k, i, j))) continue;
        ++tried;
        const MissionPlan p = plan_mission(stages, m, current, V[0].departures[k], V[0].grid.x(i), V[0].grid.y(j));
        INFO("launch +" << V[0].departures[k] << " s at node (" << i << ", " << j << "): plan " << p.total_s()
                        << " s, V " << p.expected_s << " s, status " << to_string(p.status));
        REQUIRE(p.status == TrajectoryStatus::reached);
        ++reached;
        CHECK(p.end >= m.recovery_window.start - 1e-6);
        CHECK(p.end <= m.recovery_window.end + 1e-6);
        for (const MissionLeg& leg : p.legs) waited += leg.wait_s > 1;
        const double off = std::fabs(p.total_s() - p.expected_s) / p.expected_s;
        worst = std::max(worst, off);
        beyond_1pc += off > 0.01;
        CHECK(off <= 0.025);

        const MissionPlan f = plan_mission(stages, m, current, V[0].departures[k], V[0].grid.x(i), V[0].grid.y(j),
                                           MissionPolicy::optimal, &fastest);
        INFO("with the fastest legs: plan " << f.total_s() << " s, status " << to_string(f.status));
        REQUIRE(f.status == TrajectoryStatus::reached);
        CHECK(f.end <= m.recovery_window.end + 1e-6);
        for (std::size_t l = 0; l + 1 < f.legs.size() && l + 1 < p.legs.size(); ++l)
          CHECK(f.legs[l].path.arrival <= p.legs[l].path.arrival + 60);  // never later than the stage's path
        worst_fastest = std::max(worst_fastest, std::fabs(f.total_s() - f.expected_s) / f.expected_s);
        CHECK(std::fabs(f.total_s() - f.expected_s) <= 0.025 * f.expected_s);
      }
  INFO(reached << " of " << tried << " plans reached; " << waited << " waits; worst |plan - V| / V " << worst << ", "
               << beyond_1pc << " beyond 1 %; with the fastest legs worst " << worst_fastest);
  // Within 1 % but next to a deadline, where V interpolates between launches that make it and
  // launches that do not (docs/missions.md, "Accuracy").
  CHECK(beyond_1pc <= tried / 20);
  CHECK(tried >= 20);
  CHECK(waited > 0);
}
