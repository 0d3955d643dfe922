// Optimal trajectories against exact answers: the straight line of a uniform steady current
// (case 1, the look-ahead path too), the shortest path around a disc obstacle (case 4), and paths from either side of
// the line where optimal paths split around an island; and a path leaving at the window's
// last departure, steered en route through the margin, against the graph reference; V and
// paths from cells the shoreline cuts.
#include <catch2/catch.hpp>

#include <cmath>
#include <tuple>
#include <vector>

#include "core/solver/value_solver.hpp"
#include "planners/lookahead_path.hpp"
#include "planners/trajectory.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/reference_least_time.hpp"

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
    // The look-ahead path (planners/lookahead_path.hpp) too: never quicker than the exact
    // time; headings every 3.75 degrees, re-decided every 100 s, lose little of it.
    const Trajectory ahead = lookahead_path(value, current, kTarget, t0, x0, y0, RunningCost::minimum_time(r), 6 * 3600.0);
    REQUIRE(ahead.status == TrajectoryStatus::reached);
    CAPTURE(ahead.travel_time_s());
    CHECK(ahead.travel_time_s() >= T * (1 - 1e-6));
    CHECK(ahead.travel_time_s() <= 1.005 * T);
    CHECK(ahead.expected_time_s == t.expected_time_s);
    CHECK(std::hypot(ahead.points.back().x_m - px, ahead.points.back().y_m - py) < 100.0);
    CHECK(ahead.points.back().time == ahead.arrival);
  }
}

TEST_CASE("a path that leaves late in the window is steered by V en route, after the last departure") {
  // A jet along y = 7 km, 0.9 m/s towards the target until 2h45, then turning against it
  // within half an hour; a window of 2 h and a margin of 4 h, so paths from the last
  // departure run two hours into the margin, where no plan departs. Leaving at 2 h, the jet is
  // not worth the detour; steered by the last departure's V all the way (as before
  // 2026-12-20) a vehicle still seeks it after it has turned.
  const double r = 1.0;
  const FlowField flow = [] {
    FlowField f = test::uniform_flow(101, 101, 100.0, test::every(600, 6 * 3600.0), [](double) {
      return std::pair<double, double>{0.0, 0.0};
    });
    const std::size_t n = f.grid.size();
    for (std::size_t k = 0; k < f.times.size(); ++k)
      for (int j = 0; j < 101; ++j) {
        const double jet = 0.9 * std::tanh((2.75 * 3600 - f.times[k]) / 900) * std::exp(-std::pow((100.0 * j - 7000) / 1200, 2));
        for (int i = 0; i < 101; ++i) f.u_mps[k * n + f.grid.index(i, j)] = static_cast<float>(jet);
      }
    return f;
  }();
  const ValueFunction V = solve(flow, r, 2 * 3600.0, 4 * 3600.0);
  // En route: two within each of the 12 departure steps, then every 200 s of the margin, not its end.
  REQUIRE(V.en_route_times.size() == 12 * 2 + 71);
  CHECK(V.en_route_times.front() == Approx(V.departures.front() + 200));
  CHECK(V.en_route_times[24] == Approx(V.departures.back() + 200));
  ValueFunction stale = V;
  stale.en_route_times.clear();
  stale.en_route_seconds.clear();
  const ValueSampler value(V), stale_value(stale);
  const CurrentSampler current(flow);
  const double t0 = V.departures.back();
  const test::ReferenceLeastTime reference(flow, kTarget, r);  // the graph search, no solver code
  for (const auto& [x0, y0, stale_at_least] :
       std::vector<std::tuple<double, double, double>>{{1000, 5000, 1.5}, {1500, 6000, 1.08}, {500, 4000, 1.01}}) {
    INFO("departure (" << x0 << ", " << y0 << ") at the last departure");
    const double least = reference.least_time(t0, x0, y0);
    const Trajectory t = optimal_trajectory(value, current, kTarget, t0, x0, y0);
    REQUIRE(t.status == TrajectoryStatus::reached);
    CHECK(t.expected_time_s > 0.995 * least);
    CHECK(t.expected_time_s < 1.01 * least);
    CHECK(t.travel_time_s() == Approx(t.expected_time_s).epsilon(0.01));
    // Measured 2026-12-20: V 0.14 to 0.27 % below the graph, the paths within 0.05 % of V;
    // steered by the stale V's feedback law, 63 %, 10 % and 1.8 % late. (The look-ahead path,
    // which flies its legs in the forecast's current, brings the first two under 50 % and 8 % late even so:
    // the feedback law alone shows what the en-route layers mend.)
    TrajectoryOptions feedback_only;
    feedback_only.lookahead = false;
    const Trajectory s = optimal_trajectory(stale_value, current, kTarget, t0, x0, y0, feedback_only);
    CHECK((s.status != TrajectoryStatus::reached || s.travel_time_s() > stale_at_least * t.expected_time_s));
  }
}

TEST_CASE("paths along a shore read V as the solver did, over the cut cells' shore points") {
  // Case 4, still water: from starts in cells the island's shoreline cuts, the way runs along
  // the shore. There V is the solver's own interpolation over the shore points; a plane fitted
  // to the water nodes (without them) extrapolates below what any path can do.
  const FlowField flow = test::island_flow(0.0);
  const ValueFunction V = solve(flow, 1.0, 2 * 3600.0, 4 * 3600.0);
  REQUIRE(!V.shore_edges.empty());
  REQUIRE(V.shore_seconds.size() == V.kept_layers() * V.shore_edges.size());
  const CurrentSampler current(flow);
  const ValueSampler value(V, &current), fitted(V);
  // Measured 2026-12-20: V 0.13 to 0.45 % above the exact time, the paths 0.06 to 0.24 %;
  // fitted, V is 1.5 % below it from (3980, 5000).
  for (const auto& [x0, y0] : std::vector<std::pair<double, double>>{{3950, 5050}, {3980, 5000}, {4270, 4270}, {4990, 3975}}) {
    INFO("departure (" << x0 << ", " << y0 << ")");
    const double exact = around_disc(x0, y0, 5000, 5000, 1000);
    const Trajectory t = optimal_trajectory(value, current, kTarget, 0, x0, y0);
    REQUIRE(t.status == TrajectoryStatus::reached);
    CHECK(t.expected_time_s >= exact);
    CHECK(t.expected_time_s <= 1.01 * exact);
    CHECK(t.travel_time_s() >= 0.999 * exact);
    CHECK(t.travel_time_s() == Approx(t.expected_time_s).epsilon(0.01));
    for (const TrajectoryPoint& q : t.points) CHECK(std::hypot(q.x_m - 5000, q.y_m - 5000) > 1000 - 1.5);
  }
  CHECK(*fitted.value(0, 3980, 5000) < 0.99 * around_disc(3980, 5000, 5000, 5000, 1000));
}

TEST_CASE("departures from which the target cannot be reached say so and give no path") {
  const FlowField flow = test::island_flow(0.0);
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
    const FlowField flow = test::island_flow(u);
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
