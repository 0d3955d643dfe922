// The look-ahead path (planners/lookahead_path.hpp) against exact answers: the shortest way
// round a disc obstacle in still water (case 4), never on the obstacle; and optimal_trajectory
// keeping the quicker of it and the feedback law's path. (Case 1, the straight line of a uniform
// steady current: tests/test_planners_trajectory.cpp.)
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "core/solver/value_solver.hpp"
#include "planners/lookahead_path.hpp"
#include "planners/trajectory.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/path_checks.hpp"

using namespace tideplan;

namespace {

const TargetDisc kTarget{8000, 5000, 100};

ValueFunction solve(const FlowField& flow, double r, double duration_s, double margin_s) {
  const DepartureWindow w = DepartureWindow::from_duration(0, duration_s, 600, margin_s);
  return solve_value_function(flow, kTarget, r, w, SolverSettings{});
}

}  // namespace

TEST_CASE("round a disc obstacle in still water the look-ahead path is the shortest way, never on the obstacle") {
  const FlowField flow = test::island_flow(0.0);
  const ValueFunction V = solve(flow, 1.0, 2 * 3600.0, 4 * 3600.0);
  const ValueSampler value(V);
  const CurrentSampler current(flow);
  for (const double y0 : {4850.0, 5150.0, 3500.0}) {
    INFO("departure (1500, " << y0 << ")");
    const Trajectory t = lookahead_path(value, current, kTarget, 0, 1500, y0, RunningCost::minimum_time(1.0), 6 * 3600.0);
    REQUIRE(t.status == TrajectoryStatus::reached);
    // Case 4: tangent, arc, tangent (exact-solutions.md).
    const double px = 1500 - 5000, py = y0 - 5000, cx = kTarget.x_m - 5000, cy = kTarget.y_m - 5000, a = 1000;
    const double dp = std::hypot(px, py), dc = std::hypot(cx, cy);
    const double arc = std::acos((px * cx + py * cy) / (dp * dc)) - std::acos(a / dp) - std::acos(a / dc);
    const double exact = arc <= 0 ? std::hypot(kTarget.x_m - 1500, kTarget.y_m - y0) - kTarget.radius_m
                                  : std::sqrt(dp * dp - a * a) + std::sqrt(dc * dc - a * a) + a * arc - kTarget.radius_m;
    CAPTURE(exact, t.travel_time_s());
    CHECK(t.travel_time_s() >= 0.999 * exact);
    CHECK(t.travel_time_s() <= 1.01 * exact);
    CHECK(t.path_length_m == Approx(t.travel_time_s()).epsilon(1e-6));  // still water: speed 1 m/s over ground
    // Never on the island (the bilinear clearance's zero lies within h^2 / 8a of the circle).
    for (const TrajectoryPoint& q : t.points) CHECK(std::hypot(q.x_m - 5000, q.y_m - 5000) > 1000 - 1.5);
    CHECK(t.departure == 0);
    test::check_path_points(t, kTarget);
  }
}

TEST_CASE("optimal_trajectory keeps the quicker of the feedback path and the look-ahead path") {
  // An island in a current of 0.9 m/s east, the vehicle 1 m/s: from beside the target, against
  // the current, the feedback law's path runs up to 1 % late (2026-12-22: 4 of 163 starts on a
  // 700 m lattice over 0.5 % late, all four within 0.3 % by the look-ahead path).
  const FlowField flow = test::island_flow(0.9);
  const ValueFunction V = solve(flow, 1.0, 2 * 3600.0, 4 * 3600.0);
  const ValueSampler value(V);
  const CurrentSampler current(flow);
  int tried = 0, won = 0;
  for (const auto& [x0, y0] : std::vector<std::pair<double, double>>{
           {7500, 3300}, {7500, 4000}, {7500, 6100}, {7500, 6800}, {1500, 2000}, {3000, 8000}}) {
    INFO("departure (" << x0 << ", " << y0 << ")");
    TrajectoryOptions only_feedback;
    only_feedback.lookahead = false;
    const Trajectory feedback = optimal_trajectory(value, current, kTarget, 0, x0, y0, only_feedback);
    const Trajectory ahead = lookahead_path(value, current, kTarget, 0, x0, y0, RunningCost::minimum_time(1.0), 6 * 3600.0);
    const Trajectory kept = optimal_trajectory(value, current, kTarget, 0, x0, y0);
    REQUIRE(feedback.status == TrajectoryStatus::reached);
    REQUIRE(kept.status == TrajectoryStatus::reached);
    CAPTURE(feedback.expected_time_s, feedback.travel_time_s(), ahead.travel_time_s(), kept.travel_time_s());
    const bool late = feedback.travel_time_s() > 1.005 * feedback.expected_time_s;
    tried += late;
    won += late && ahead.status == TrajectoryStatus::reached && ahead.arrival < feedback.arrival;
    const double quicker = late && ahead.status == TrajectoryStatus::reached ? std::min(feedback.arrival, ahead.arrival)
                                                                             : feedback.arrival;
    CHECK(kept.arrival == quicker);
    CHECK(std::fabs(kept.travel_time_s() - kept.expected_time_s) <= 0.01 * kept.expected_time_s);
    for (const TrajectoryPoint& q : kept.points) CHECK(std::hypot(q.x_m - 5000, q.y_m - 5000) > 1000 - 1.5);
  }
  CHECK(tried >= 2);  // the look-ahead path was tried ...
  CHECK(won >= 1);    // ... and quicker somewhere, so kept there (the check above)
}
