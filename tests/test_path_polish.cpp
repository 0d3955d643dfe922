// Polished paths (planners/path_polish.hpp) against exact answers: a dog-leg in a uniform
// steady current comes to the straight line of case 1, a wide way round an island in still
// water to case 4's tangent, arc and tangent, never over the island; and never later than the
// path it started from.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "planners/path_polish.hpp"
#include "tests/support/exact_solutions.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/path_checks.hpp"

using namespace tideplan;

namespace {

const TargetDisc kTarget{8000, 5000, 100};

// A seed with points as the steering laws give them: from (x0, y0) at t = 0, the ground track
// aimed at each waypoint in turn (the last the disc's centre), by steps of 2 s (exact in a
// uniform steady current), each point carrying the heading through the water.
Trajectory waypoint_path(const CurrentSampler& current, double r, double x0, double y0,
                         const std::vector<std::pair<double, double>>& waypoints) {
  Trajectory tr;
  tr.status = TrajectoryStatus::lost;
  double t = 0, x = x0, y = y0;
  std::size_t w = 0;
  while (t < 8 * 3600.0) {
    double u = 0, v = 0;
    REQUIRE(current.current(t, x, y, u, v));
    if (w + 1 < waypoints.size() && std::hypot(waypoints[w].first - x, waypoints[w].second - y) < 20) ++w;
    const double dx = waypoints[w].first - x, dy = waypoints[w].second - y, d = std::hypot(dx, dy);
    const double nx = dx / d, ny = dy / d;
    const double across = -u * ny + v * nx;  // the current across the track, cancelled by the heading
    const double ex = -across / r * -ny + std::sqrt(1 - across * across / (r * r)) * nx;
    const double ey = -across / r * nx + std::sqrt(1 - across * across / (r * r)) * ny;
    const double dt = 2, sx = dt * (u + r * ex), sy = dt * (v + r * ey);
    tr.points.push_back({t, x, y, compass_heading_deg(ex, ey), std::hypot(sx, sy) / dt, tr.path_length_m});
    if (kTarget.meets(x, y, sx, sy)) {
      const double f = kTarget.entry_fraction(x, y, sx, sy);
      tr.path_length_m += f * std::hypot(sx, sy);
      tr.arrival = t + f * dt;
      tr.points.push_back({tr.arrival, x + f * sx, y + f * sy, compass_heading_deg(ex, ey), std::hypot(sx, sy) / dt,
                           tr.path_length_m});
      tr.status = TrajectoryStatus::reached;
      return tr;
    }
    t += dt, x += sx, y += sy, tr.path_length_m += std::hypot(sx, sy);
  }
  return tr;
}

// The least distance from (cx, cy) to the segment from a to b.
double distance_to_segment(double cx, double cy, const TrajectoryPoint& a, const TrajectoryPoint& b) {
  const double sx = b.x_m - a.x_m, sy = b.y_m - a.y_m, s2 = sx * sx + sy * sy;
  const double f = s2 > 0 ? std::clamp(((cx - a.x_m) * sx + (cy - a.y_m) * sy) / s2, 0.0, 1.0) : 0.0;
  return std::hypot(a.x_m + f * sx - cx, a.y_m + f * sy - cy);
}

}  // namespace

TEST_CASE("a dog-leg polished in a uniform steady current comes to case 1's straight line") {
  const double wx = 0.4, wy = -0.2, r = 1.0;
  const FlowField flow = test::uniform_flow(101, 101, 100.0, {0.0, 8 * 3600.0}, [&](double) {
    return std::pair<double, double>{wx, wy};
  });
  const CurrentSampler current(flow);
  const double x0 = 1500, y0 = 3500;
  const double exact = test::exact_uniform_steady(x0, y0, kTarget.x_m, kTarget.y_m, kTarget.radius_m, r, wx, wy);
  Trajectory seed = waypoint_path(current, r, x0, y0, {{3000, 6500}, {kTarget.x_m, kTarget.y_m}});
  REQUIRE(seed.status == TrajectoryStatus::reached);
  seed.expected_time_s = exact;
  REQUIRE(seed.travel_time_s() > 1.1 * exact);  // a detour worth polishing
  const Trajectory polished = polish_path(seed, current, kTarget, RunningCost::minimum_time(r), INFINITY);
  CAPTURE(exact, seed.travel_time_s(), polished.travel_time_s());
  REQUIRE(polished.status == TrajectoryStatus::reached);
  // A local search: from the dog-leg's +45 % to +1.0 % (2026-12-25); the paths it is for start
  // within a few per cent (docs/planners.md, "Polished paths").
  CHECK(polished.travel_time_s() <= 1.015 * exact);
  CHECK(polished.travel_time_s() >= 0.9999 * exact);  // a feasible path: never below the least time
  CHECK(polished.expected_time_s == exact);
  test::check_path_points(polished, kTarget);
}

TEST_CASE("a wide way round an island polished in still water comes to case 4's, never over the island") {
  const FlowField flow = test::island_flow(0.0);
  const CurrentSampler current(flow);
  const double r = 1.0, x0 = 1500, y0 = 4850;
  // Case 4: tangent, arc, tangent (exact-solutions.md), round the island of radius 1 km at (5 km, 5 km).
  const double px = x0 - 5000, py = y0 - 5000, cx = kTarget.x_m - 5000, cy = kTarget.y_m - 5000, a = 1000;
  const double dp = std::hypot(px, py), dc = std::hypot(cx, cy);
  const double arc = std::acos((px * cx + py * cy) / (dp * dc)) - std::acos(a / dp) - std::acos(a / dc);
  REQUIRE(arc > 0);
  const double exact = (std::sqrt(dp * dp - a * a) + std::sqrt(dc * dc - a * a) + a * arc - kTarget.radius_m) / r;
  // North of the island, 300 m clear of it.
  const Trajectory seed = waypoint_path(current, r, x0, y0, {{4000, 6100}, {5000, 6300}, {6000, 6100}, {kTarget.x_m, kTarget.y_m}});
  REQUIRE(seed.status == TrajectoryStatus::reached);
  REQUIRE(seed.travel_time_s() > 1.02 * exact);
  const Trajectory polished = polish_path(seed, current, kTarget, RunningCost::minimum_time(r), INFINITY);
  CAPTURE(exact, seed.travel_time_s(), polished.travel_time_s());
  REQUIRE(polished.status == TrajectoryStatus::reached);
  CHECK(polished.travel_time_s() < seed.travel_time_s());
  CHECK(polished.travel_time_s() <= 1.025 * exact);  // +5.1 % -> +1.7 % (2026-12-25)
  // A feasible path: not below the least time, less what the island's outline on the grid
  // gives (the bilinear clearance of the distance to the circle passes within 2 m inside it).
  CHECK(polished.travel_time_s() >= exact - 10);
  test::check_path_points(polished, kTarget);
  double closest = INFINITY;
  for (std::size_t k = 1; k < polished.points.size(); ++k)
    closest = std::min(closest, distance_to_segment(5000, 5000, polished.points[k - 1], polished.points[k]));
  CAPTURE(closest);
  CHECK(closest >= 1000 - 2);
}

TEST_CASE("a path at the least time stays there, and one that did not arrive is returned as it was") {
  const double wx = 0.4, wy = -0.2, r = 1.0;
  const FlowField flow = test::uniform_flow(101, 101, 100.0, {0.0, 8 * 3600.0}, [&](double) {
    return std::pair<double, double>{wx, wy};
  });
  const CurrentSampler current(flow);
  const Trajectory straight = waypoint_path(current, r, 1500, 3500, {{kTarget.x_m, kTarget.y_m}});
  REQUIRE(straight.status == TrajectoryStatus::reached);
  // Aimed at the centre, 2.7 s longer than the least time (which aims where it meets the disc).
  const double exact = test::exact_uniform_steady(1500, 3500, kTarget.x_m, kTarget.y_m, kTarget.radius_m, r, wx, wy);
  REQUIRE(straight.travel_time_s() <= exact + 5);
  const Trajectory polished = polish_path(straight, current, kTarget, RunningCost::minimum_time(r), INFINITY);
  CAPTURE(exact, straight.travel_time_s(), polished.travel_time_s());
  CHECK(polished.travel_time_s() <= straight.travel_time_s());
  CHECK(polished.travel_time_s() >= exact - 0.01);
  CHECK(polished.travel_time_s() <= exact + 0.5);
  Trajectory lost = straight;
  lost.status = TrajectoryStatus::lost;
  CHECK(polish_path(lost, current, kTarget, RunningCost::minimum_time(r), INFINITY).points.size() == straight.points.size());
}
