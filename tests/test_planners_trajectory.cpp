// Optimal trajectories against exact answers: the straight line of a uniform steady current
// (case 1), the shortest path around a disc obstacle (case 4), and paths from either side of
// the line where optimal paths split around an island.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/solver/value_solver.hpp"
#include "planners/trajectory.hpp"
#include "tests/support/fixtures.hpp"

using namespace tideplan;

namespace {

const TargetDisc kTarget{8000, 5000, 100};

ValueFunction solve(const FlowField& flow, double r, double duration_s, double margin_s) {
  const DepartureWindow w = DepartureWindow::from_duration(0, duration_s, 600, margin_s);
  return solve_value_function(flow, kTarget, r, w, SolverSettings{});
}

// Shortest path from P to the target disc around the obstacle disc (O, a), case 4.
double around_disc(double px, double py, double ox, double oy, double a) {
  const double cx = kTarget.x_m, cy = kTarget.y_m;
  const double dp = std::hypot(px - ox, py - oy), dc = std::hypot(cx - ox, cy - oy);
  const double angle = std::acos(((px - ox) * (cx - ox) + (py - oy) * (cy - oy)) / (dp * dc));
  const double arc = angle - std::acos(a / dp) - std::acos(a / dc);
  if (arc <= 0) return std::hypot(cx - px, cy - py) - kTarget.radius_m;
  return std::sqrt(dp * dp - a * a) + std::sqrt(dc * dc - a * a) + a * arc - kTarget.radius_m;
}

FlowField island_flow(double u) {
  FlowField f = test::uniform_flow(101, 101, 100.0, {0.0, 8 * 3600.0}, [u](double) {
    return std::pair<double, double>{u, 0.0};
  });
  // The island by its true outline: the clearance is the distance to the circle.
  for (std::size_t k = 0; k < 2; ++k)
    for (int j = 0; j < 101; ++j)
      for (int i = 0; i < 101; ++i) {
        const double d = std::hypot(f.grid.x(i) - 5000, f.grid.y(j) - 5000) - 1000;
        f.clearance_m.push_back(static_cast<float>(d));
      }
  f.flags_from_clearance();
  return f;
}

// y where the path crosses x = 5000 (the island's meridian).
double crossing_y(const Trajectory& t) {
  for (std::size_t k = 1; k < t.points.size(); ++k) {
    const auto &a = t.points[k - 1], &b = t.points[k];
    if (a.x_m < 5000 && b.x_m >= 5000) return a.y_m + (b.y_m - a.y_m) * (5000 - a.x_m) / (b.x_m - a.x_m);
  }
  return NAN;
}

}  // namespace

TEST_CASE("in a uniform steady current the optimal path is the exact straight line") {
  const double wx = 0.4, wy = 0.3, r = 1.0;
  const FlowField flow = test::uniform_flow(101, 101, 100.0, {0.0, 6 * 3600.0}, [&](double) {
    return std::pair<double, double>{wx, wy};
  });
  const ValueFunction V = solve(flow, r, 2 * 3600.0, 3 * 3600.0);
  const ValueSampler value(V);
  const CurrentSampler current(flow);
  for (const auto& [x0, y0, t0] : std::vector<std::tuple<double, double, double>>{
           {1500, 2000, 0}, {500, 9000, 1200}, {9500, 500, 3000}, {3000, 5200, 600}}) {
    INFO("departure (" << x0 << ", " << y0 << ") at " << t0);
    const Trajectory t = optimal_trajectory(value, current, kTarget, t0, x0, y0);
    REQUIRE(t.status == TrajectoryStatus::reached);
    const double T = arrival_time_uniform(kTarget.x_m - x0, kTarget.y_m - y0, wx, wy, r, kTarget.radius_m);
    // The ground track runs to the contact point p of the disc with the drifted reach.
    const double ax = x0 + wx * T, ay = y0 + wy * T;
    const double d = std::hypot(kTarget.x_m - ax, kTarget.y_m - ay);
    const double px = kTarget.x_m - kTarget.radius_m * (kTarget.x_m - ax) / d;
    const double py = kTarget.y_m - kTarget.radius_m * (kTarget.y_m - ay) / d;
    const double lx = px - x0, ly = py - y0, len = std::hypot(lx, ly);
    double deviation = 0;
    for (const TrajectoryPoint& q : t.points)
      deviation = std::max(deviation, std::fabs((q.x_m - x0) * ly - (q.y_m - y0) * lx) / len);
    CHECK(deviation < 100.0);  // one cell
    CHECK(std::hypot(t.points.back().x_m - px, t.points.back().y_m - py) < 100.0);
    CHECK(std::fabs(t.travel_time_s() - t.expected_time_s) < 0.01 * t.expected_time_s);
    CHECK(std::fabs(t.travel_time_s() - T) < 0.01 * T);
    CHECK(t.path_length_m == Approx(len).epsilon(0.01));
    // Recorded quantities: constant heading, speed over ground |w + r e|, times increasing.
    const TrajectoryPoint& mid = t.points[t.points.size() / 2];
    const double ex = (px - x0) / T - wx, ey = (py - y0) / T - wy;  // r e
    const double heading = std::fmod(std::atan2(ex, ey) * 180 / M_PI + 360, 360);
    CHECK(std::fabs(mid.heading_deg - heading) < 3.0);
    CHECK(mid.speed_over_ground_mps == Approx(len / T).epsilon(0.02));
    for (std::size_t k = 1; k < t.points.size(); ++k) CHECK(t.points[k].time > t.points[k - 1].time);
    CHECK(t.points.front().time == t0);
    CHECK(t.points.back().time == t.arrival);
  }
}

TEST_CASE("departures from which the target cannot be reached say so and give no path") {
  const FlowField flow = island_flow(0.0);
  // No arrival margin: from far away, the last departures cannot arrive in time.
  const ValueFunction V = solve(flow, 1.0, 2 * 3600.0, 0.0);
  const ValueSampler value(V);
  const CurrentSampler current(flow);
  const Trajectory late = optimal_trajectory(value, current, kTarget, 2 * 3600.0, 500, 500);
  CHECK(late.status == TrajectoryStatus::unreachable);
  CHECK(late.points.empty());
  const Trajectory on_land = optimal_trajectory(value, current, kTarget, 0, 5000, 5000);
  CHECK(on_land.status == TrajectoryStatus::unreachable);
  CHECK(on_land.points.empty());
  const Trajectory early = optimal_trajectory(value, current, kTarget, 0, 3000, 2000);
  CHECK(early.status == TrajectoryStatus::reached);
}

TEST_CASE("paths from either side of the splitting line pass on different sides of an island") {
  for (const double u : {0.0, 0.3}) {
    INFO("current " << u << " m/s east");
    const FlowField flow = island_flow(u);
    const ValueFunction V = solve(flow, 1.0, 2 * 3600.0, 4 * 3600.0);
    const ValueSampler value(V);
    const CurrentSampler current(flow);
    const Trajectory south = optimal_trajectory(value, current, kTarget, 0, 1500, 4850);
    const Trajectory north = optimal_trajectory(value, current, kTarget, 0, 1500, 5150);
    REQUIRE(south.status == TrajectoryStatus::reached);
    REQUIRE(north.status == TrajectoryStatus::reached);
    CHECK(crossing_y(south) < 4000);
    CHECK(crossing_y(north) > 6000);
    for (const Trajectory* t : {&south, &north}) {
      CAPTURE(t->travel_time_s(), t->expected_time_s);
      CHECK(std::fabs(t->travel_time_s() - t->expected_time_s) < 0.01 * t->expected_time_s);
      // Never on the island: the bilinear clearance's zero lies inside a circle of radius a
      // by about h^2 / 8a (1.25 m here), the outline's accuracy at this grid.
      for (const TrajectoryPoint& q : t->points) CHECK(std::hypot(q.x_m - 5000, q.y_m - 5000) > 1000 - 1.5);
    }
    if (u == 0.0) {
      // Case 4: the shortest way round the circle itself.
      for (const Trajectory* t : {&south, &north}) {
        const auto& p0 = t->points.front();
        const double exact = around_disc(p0.x_m, p0.y_m, 5000, 5000, 1000);
        CHECK(t->travel_time_s() >= 0.999 * exact);
        CHECK(t->travel_time_s() <= 1.01 * exact);
        CHECK(t->path_length_m == Approx(t->travel_time_s()).epsilon(0.01));
      }
    }
  }
}
