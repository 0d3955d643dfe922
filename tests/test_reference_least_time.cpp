// The test-only reference for least times (tests/support/reference_least_time.hpp: a
// time-dependent label-setting search on the flow grid) against exact cases 1, 2 and 4 of
// ../reference/exact-solutions.md on a 10 km square at 100 m, and its convergence as the
// number of headings grows (K = 2, 5, 7: 16, 80, 144 headings); its waits, drifting and polished
// paths at gates that open later, in still water and in a current stronger than the vehicle.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "tests/support/exact_solutions.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/reference_least_time.hpp"

using namespace tideplan;
using namespace tideplan::test;

namespace {

struct RelStats {
  double median = 0, mean = 0, mean_signed = 0, max = 0, min_signed = 0;
  std::size_t count = 0;
  std::string str() const {
    char buf[200];
    std::snprintf(buf, sizeof buf, "n %zu: median %.3f %%, mean %.3f %% (signed %+.3f %%), max %.3f %%, most negative %+.3f %%",
                  count, 100 * median, 100 * mean, 100 * mean_signed, 100 * max, 100 * min_signed);
    return buf;
  }
};

// Relative errors (ref - exact) / exact.
RelStats rel_stats(const std::vector<double>& ref, const std::vector<double>& exact) {
  std::vector<double> a;
  RelStats s;
  for (std::size_t k = 0; k < ref.size(); ++k) {
    if (!(exact[k] > 0) || !std::isfinite(exact[k])) continue;
    const double e = std::isfinite(ref[k]) ? (ref[k] - exact[k]) / exact[k] : 1e9;
    a.push_back(std::fabs(e));
    s.mean_signed += e;
    s.min_signed = std::min(s.min_signed, e);
  }
  s.count = a.size();
  if (a.empty()) return s;
  s.mean_signed /= a.size();
  for (double e : a) s.mean += e;
  s.mean /= a.size();
  s.max = *std::max_element(a.begin(), a.end());
  std::nth_element(a.begin(), a.begin() + a.size() / 2, a.end());
  s.median = a[a.size() / 2];
  return s;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Every `step`-th node of the interior [lo, hi] (node indices) as a source.
std::vector<std::pair<int, int>> source_nodes(int lo, int hi, int step) {
  std::vector<std::pair<int, int>> s;
  for (int j = lo; j <= hi; j += step)
    for (int i = lo; i <= hi; i += step) s.push_back({i, j});
  return s;
}

constexpr int kN = 101;         // 10 km at 100 m
constexpr double kH = 100;
const TargetDisc kTarget{8000, 5000, 100};

// Case 2: w(t) = (0.6 sin(2 pi t / 44712 s), 0.2), r = 1.
const TideUniform kTide;
FlowField tide_flow() {
  return uniform_flow(kN, kN, kH, every(600, 86400), [](double t) {
    return std::pair{kTide.w0 * std::sin(2 * std::numbers::pi * t / kTide.period_s), kTide.wy};
  });
}

// True when the optimal path of case 2 (constant heading towards c - x - W(T)) stays on the
// grid, so that the bounded grid cannot make the reference longer than the exact value.
bool tide_path_on_grid(double t, double x, double y, double T) {
  const double gx = kTarget.x_m - x - kTide.drift_x(t, T), gy = kTarget.y_m - y - kTide.wy * T;
  const double L = std::hypot(gx, gy);
  const double ux = L > 0 ? gx / L : 0, uy = L > 0 ? gy / L : 0;
  for (int k = 0; k <= 50; ++k) {
    const double s = T * k / 50;
    const double px = x + ux * s + kTide.drift_x(t, s), py = y + uy * s + kTide.wy * s;
    if (px < 0 || py < 0 || px > (kN - 1) * kH || py > (kN - 1) * kH) return false;
  }
  return true;
}

// A uniform current (u, 0) and a wall across the whole grid at x = 5000 m (node column 50) in
// the layers before t = 1800 s.
FlowField gated_flow(double u) {
  FlowField flow = uniform_flow(kN, kN, kH, {0.0, 1790.0, 1800.0, 86400.0}, [=](double) { return std::pair{u, 0.0}; });
  const std::size_t n = flow.grid.size();
  for (std::size_t k = 0; k < 2; ++k)
    for (int j = 0; j < kN; ++j) flow.obstacle[k * n + flow.grid.index(50, j)] = 1;
  return flow;
}

struct TideQueries {
  std::vector<LeastTimeQuery> q;
  std::vector<double> exact;
};
TideQueries tide_queries(int step, const std::vector<double>& departures) {
  TideQueries out;
  for (double t : departures)
    for (auto [i, j] : source_nodes(5, 95, step)) {
      const double x = i * kH, y = j * kH;
      const double ex = exact_tide_uniform(kTide, t, x, y, kTarget.x_m, kTarget.y_m, kTarget.radius_m, 1.0, 43200);
      if (!(ex > 0) || !std::isfinite(ex) || !tide_path_on_grid(t, x, y, ex)) continue;
      out.q.push_back({t, x, y});
      out.exact.push_back(ex);
    }
  return out;
}

}  // namespace

TEST_CASE("reference: case 1, uniform steady current (0.5, -0.3), r = 1, K = 5") {
  const double wx = 0.5, wy = -0.3;
  const FlowField flow = uniform_flow(kN, kN, kH, {0.0, 86400.0}, [&](double) { return std::pair{wx, wy}; });
  const ReferenceLeastTime ref(flow, kTarget, 1.0, ReferenceOptions{});
  CHECK(ref.headings() == 80);
  std::vector<LeastTimeQuery> q;
  std::vector<double> exact;
  for (auto [i, j] : source_nodes(5, 95, 10)) {
    q.push_back({0, i * kH, j * kH});
    exact.push_back(exact_uniform_steady(i * kH, j * kH, kTarget.x_m, kTarget.y_m, kTarget.radius_m, 1.0, wx, wy));
  }
  const auto t0 = std::chrono::steady_clock::now();
  const RelStats s = rel_stats(ref.least_times(q), exact);
  WARN("case 1, K = 5: " << s.str() << "; " << seconds_since(t0) << " s");
  CHECK(s.count >= 95);
  CHECK(s.median < 0.005);
  CHECK(s.max < 0.015);
  CHECK(s.min_signed > -0.002);  // a graph path is a real path: never much shorter than exact
}

TEST_CASE("reference: case 2, uniform tidal current, r = 1, K = 5, departures 0 to 6 h") {
  const FlowField flow = tide_flow();
  ReferenceOptions opt;
  opt.max_time_s = 43200;
  const ReferenceLeastTime ref(flow, kTarget, 1.0, opt);
  const TideQueries tq = tide_queries(15, {0, 7200, 14400, 21600});
  const auto t0 = std::chrono::steady_clock::now();
  const RelStats s = rel_stats(ref.least_times(tq.q), tq.exact);
  WARN("case 2, K = 5: " << s.str() << "; " << seconds_since(t0) << " s");
  CHECK(s.count >= 80);
  CHECK(s.median < 0.005);
  CHECK(s.max < 0.015);
  CHECK(s.min_signed > -0.002);
}

TEST_CASE("reference: case 4, no current, disc obstacle with its exact clearance, K = 5") {
  const double ox = 5000, oy = 5000, rho = 1000;
  FlowField flow = uniform_flow(kN, kN, kH, {0.0, 86400.0}, [](double) { return std::pair{0.0, 0.0}; });
  const std::size_t n = flow.grid.size();
  flow.clearance_m.resize(2 * n);
  for (std::size_t k = 0; k < 2; ++k)
    for (int j = 0; j < kN; ++j)
      for (int i = 0; i < kN; ++i) {
        const float c = static_cast<float>(std::hypot(i * kH - ox, j * kH - oy) - rho);
        flow.clearance_m[k * n + flow.grid.index(i, j)] = c;
        flow.obstacle[k * n + flow.grid.index(i, j)] = c <= 0;
      }
  std::vector<LeastTimeQuery> q;
  std::vector<double> exact;
  int behind = 0;
  for (auto [i, j] : source_nodes(5, 95, 10)) {
    const double x = i * kH, y = j * kH;
    if (std::hypot(x - ox, y - oy) <= rho + 1) continue;
    q.push_back({0, x, y});
    exact.push_back(exact_disc_obstacle(x, y, kTarget.x_m, kTarget.y_m, kTarget.radius_m, 1.0, ox, oy, rho));
    if (exact.back() > (std::hypot(x - kTarget.x_m, y - kTarget.y_m) - kTarget.radius_m) + 1) ++behind;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const ReferenceLeastTime ref(flow, kTarget, 1.0, ReferenceOptions{});
  const std::vector<double> v = ref.least_times(q);
  const RelStats s = rel_stats(v, exact);
  WARN("case 4, K = 5 (clearance): " << s.str() << "; " << behind << " sources behind the obstacle; "
                                      << seconds_since(t0) << " s");
  CHECK(behind >= 10);
  CHECK(s.count >= 90);
  CHECK(s.median < 0.005);
  CHECK(s.max < 0.015);
  CHECK(s.min_signed > -0.002);

  // Flags only (clearance dropped): the shoreline is halfway between nodes, so the obstacle
  // is a staircase about half a cell larger or smaller; the error stays within a cell's time.
  FlowField flags = flow;
  flags.clearance_m.clear();
  const ReferenceLeastTime ref_flags(flags, kTarget, 1.0, ReferenceOptions{});
  const std::vector<double> vf = ref_flags.least_times(q);
  double worst_s = 0;
  for (std::size_t k = 0; k < vf.size(); ++k) worst_s = std::max(worst_s, std::fabs(vf[k] - exact[k]));
  WARN("case 4, K = 5 (node flags): " << rel_stats(vf, exact).str() << ", worst " << worst_s << " s");
  CHECK(worst_s < 100);
}

TEST_CASE("reference: converges as the headings grow (K = 2, 5, 7) on case 2") {
  const FlowField flow = tide_flow();
  const TideQueries tq = tide_queries(30, {0, 10800});
  std::vector<RelStats> s;
  std::string table;
  for (int K : {2, 5, 7}) {
    ReferenceOptions opt;
    opt.K = K;
    opt.max_time_s = 43200;
    const ReferenceLeastTime ref(flow, kTarget, 1.0, opt);
    const auto t0 = std::chrono::steady_clock::now();
    s.push_back(rel_stats(ref.least_times(tq.q), tq.exact));
    table += "\n  K = " + std::to_string(K) + " (" + std::to_string(ref.headings()) + " headings): " + s.back().str() +
             "; " + std::to_string(seconds_since(t0)) + " s";
  }
  WARN("case 2 convergence in K:" << table);
  REQUIRE(s.size() == 3);
  CHECK(s[0].count >= 20);
  CHECK(s[1].mean < 0.5 * s[0].mean);
  CHECK(s[2].mean <= s[1].mean);
  CHECK(s[2].median < 0.005);
}

TEST_CASE("reference: sources inside the disc, off the nodes, in an obstacle, and the horizon") {
  const FlowField flow = uniform_flow(kN, kN, kH, {0.0, 86400.0}, [](double) { return std::pair{0.0, 0.0}; });
  ReferenceOptions opt;
  opt.max_time_s = 2000;
  const ReferenceLeastTime ref(flow, kTarget, 1.0, opt);
  CHECK(ref.least_time(0, 8050, 5020) == 0);
  // Off the nodes, straight east along a node row and off it: exact in still water.
  CHECK(ref.least_time(0, 6543.0, 5000.0) == Approx(1357.0).margin(0.5));
  const double d = std::hypot(8000 - 6543.0, 5000 - 5037.0) - 100;
  CHECK(ref.least_time(0, 6543.0, 5037.0) == Approx(d).epsilon(0.005));
  // Beyond the horizon of 2000 s.
  CHECK(std::isinf(ref.least_time(0, 5000, 5000)));
  // Off the grid.
  CHECK(std::isinf(ref.least_time(0, -50, 5000)));
  // In an obstacle (flags).
  FlowField blocked = flow;
  blocked.obstacle[flow.grid.index(70, 50)] = 1;
  blocked.obstacle[flow.grid.size() + flow.grid.index(70, 50)] = 1;
  const ReferenceLeastTime ref_blocked(blocked, kTarget, 1.0, opt);
  CHECK(std::isinf(ref_blocked.least_time(0, 7000, 5000)));
  // A current stronger than the vehicle against it: cannot make headway on that row.
  const FlowField strong = uniform_flow(kN, kN, kH, {0.0, 86400.0}, [](double) { return std::pair{-1.5, 0.0}; });
  const ReferenceLeastTime ref_strong(strong, kTarget, 1.0, ReferenceOptions{});
  CHECK(std::isinf(ref_strong.least_time(0, 7000, 5000)));
}

TEST_CASE("reference: waits where it can hold station, for a gate that opens at t = 1800 s") {
  // Still water; a wall across the whole grid at x = 5000 m (node column 50) until t = 1800 s.
  const FlowField flow = gated_flow(0.0);
  const std::size_t n = flow.grid.size();
  ReferenceOptions opt;
  opt.keep_path = true;
  opt.wait_step_s = 300;
  // The flags make the wall the band 4950 <= x <= 5050 (nearest node), which the vehicle must
  // not enter before 1800 s; then 2950 m to the disc: 4750 s at best. In open water, detours
  // or waits get close.
  const ReferenceLeastTime ref(flow, kTarget, 1.0, opt);
  const LeastTimeResult r = ref.solve({0, 4000, 5000});
  CHECK(r.seconds >= 4750 - opt.obstacle_step_m);  // a sample may just miss the band's edge
  CHECK(r.seconds <= 4750 + 100);
  CHECK(r.max_current_ratio == 0);
  REQUIRE(r.path.size() >= 3);
  CHECK(r.path.front().t == 0);
  CHECK(r.path.back().x_m == Approx(7900).margin(10));
  // A corridor one node wide (row 50): no room for a detour, so only waiting before the wall
  // until it goes gets there (the wait ends when the wall may have gone, so the vehicle
  // meets it just after 1800 s).
  FlowField corridor = flow;
  for (std::size_t k = 0; k < corridor.times.size(); ++k)
    for (int j = 0; j < kN; ++j)
      for (int i = 0; i < kN; ++i)
        if (j != 50) corridor.obstacle[k * n + corridor.grid.index(i, j)] = 1;
  const ReferenceLeastTime in_corridor(corridor, kTarget, 1.0, opt);
  const LeastTimeResult c = in_corridor.solve({0, 4000, 5000});
  CHECK(c.seconds >= 4750 - opt.obstacle_step_m);
  CHECK(c.seconds <= 4800 + 0.5);
  CHECK(c.waited);
  // Polished, the path keeps a wait (a hold at one of its vertices) and is no shorter than the
  // gate allows, no longer than the search's.
  ReferenceOptions polished_opt = opt;
  polished_opt.polish_levels = 5;
  const LeastTimeResult p = ReferenceLeastTime(corridor, kTarget, 1.0, polished_opt).solve({0, 4000, 5000});
  CHECK(p.seconds <= c.seconds + 1e-9);
  CHECK(p.seconds >= 4750 - polished_opt.polish_obstacle_step_m);
  CHECK(std::adjacent_find(p.path.begin(), p.path.end(), [](const PathPoint& a, const PathPoint& b) {
          return b.t > a.t && b.x_m == a.x_m && b.y_m == a.y_m;
        }) != p.path.end());
  opt.wait_step_s = 0;
  const ReferenceLeastTime no_wait(corridor, kTarget, 1.0, opt);
  CHECK(std::isinf(no_wait.least_time(0, 4000, 5000)));
}

TEST_CASE("reference: a gate in a current stronger than the vehicle: drifting slowly up to it, polished") {
  // A current of 1.5 m/s east (r = 1: over ground 0.5 to 2.5 m/s downstream, no holding station)
  // and a wall across the grid at x = 5000 m (node column 50, the band 4950 <= x <= 5050 by the
  // nearest node) until t = 1800 s. From (2000, 5000) at full speed the vehicle would meet the
  // wall at 1180 s; the quickest way comes to it no sooner than 1800 s, slowed down (heading
  // against the current), then 2950 m at 2.5 m/s to the disc at x = 7900: 2980 s.
  const FlowField flow = gated_flow(1.5);
  ReferenceOptions opt;
  opt.keep_path = true;
  const LeastTimeResult graph = ReferenceLeastTime(flow, kTarget, 1.0, opt).solve({0, 2000, 5000});
  opt.polish_levels = 5;
  const LeastTimeResult polished = ReferenceLeastTime(flow, kTarget, 1.0, opt).solve({0, 2000, 5000});
  INFO("graph " << graph.seconds << " s, polished " << polished.seconds << " s, exact 2980 s");
  // The graph's way drifts (its slower speed) along some edges up to the wall: 2982 s.
  CHECK(graph.seconds >= 2980 - opt.obstacle_step_m / 2.5);
  CHECK(graph.seconds <= 2980 + 30);
  CHECK(graph.max_current_ratio >= 1.5 - 1e-6);
  CHECK(std::any_of(graph.path.begin(), graph.path.end(), [](const PathPoint& p) { return p.drifts; }));
  // Polished, every piece checked in the finer legs: still a real path, and no longer.
  CHECK(polished.seconds >= 2980 - opt.polish_obstacle_step_m / 2.5);
  CHECK(polished.seconds <= graph.seconds + 1e-9);
}

TEST_CASE("reference: case 2 with a tide stronger than the vehicle (1.5 m/s, r = 1), drifting on and off") {
  // The FIFO assumption fails here: the vehicle cannot hold station anywhere at peak flow.
  // Drifting (drift_step_s) recovers most sources; without it many are out of reach. A
  // coarser grid (200 m) keeps this quick. Numbers for the record, bounds loose.
  TideUniform tide;
  tide.w0 = 1.5;
  constexpr int n = 51;
  const double h = 10000.0 / (n - 1);
  const FlowField flow = uniform_flow(n, n, h, every(600, 86400), [&](double t) {
    return std::pair{tide.w0 * std::sin(2 * std::numbers::pi * t / tide.period_s), tide.wy};
  });
  std::vector<LeastTimeQuery> q;
  std::vector<double> exact;
  for (double t : {0.0, 14400.0})
    for (double y = 1000; y <= 9000; y += 2000)
      for (double x = 1000; x <= 9000; x += 2000) {
        const double e = exact_tide_uniform(tide, t, x, y, kTarget.x_m, kTarget.y_m, kTarget.radius_m, 1.0, 43200);
        if (!(e > 0) || !std::isfinite(e)) continue;
        // The optimal path (constant heading towards c - x - W(T)) must stay on the grid.
        const double gx = kTarget.x_m - x - tide.drift_x(t, e), gy = kTarget.y_m - y - tide.wy * e, L = std::hypot(gx, gy);
        bool on_grid = true;
        for (int k = 0; k <= 50 && on_grid; ++k) {
          const double s = e * k / 50, px = x + gx / L * s + tide.drift_x(t, s), py = y + gy / L * s + tide.wy * s;
          on_grid = px >= 0 && py >= 0 && px <= 10000 && py <= 10000;
        }
        if (!on_grid) continue;
        q.push_back({t, x, y});
        exact.push_back(e);
      }
  auto run = [&](double drift_step_s, int& unreachable, double& within_1pc, int polish_levels = 0) {
    ReferenceOptions opt;
    opt.max_leg_m = 100;
    opt.max_time_s = 43200;
    opt.drift_step_s = drift_step_s;
    opt.polish_levels = polish_levels;
    const std::vector<double> v = ReferenceLeastTime(flow, kTarget, 1.0, opt).least_times(q);
    unreachable = 0;
    int within = 0;
    for (std::size_t k = 0; k < v.size(); ++k) {
      unreachable += !std::isfinite(v[k]);
      within += std::isfinite(v[k]) && std::fabs(v[k] - exact[k]) <= 0.01 * exact[k];
    }
    within_1pc = double(within) / v.size();
    return rel_stats(v, exact);
  };
  int unreachable_drift = 0, unreachable_plain = 0;
  double within_drift = 0, within_plain = 0;
  const RelStats with_drift = run(600, unreachable_drift, within_drift);
  const RelStats plain = run(0, unreachable_plain, within_plain);
  // Polished, each piece the way the search took it (drifting or not), the paths come shorter
  // and stay real paths, never much shorter than exact.
  int unreachable_polished = 0;
  double within_polished = 0;
  const RelStats polished = run(600, unreachable_polished, within_polished, 5);
  WARN("case 2, w0 = 1.5 m/s > r, 200 m grid, K = 5:\n  drifting: " << with_drift.str() << "; " << 100 * within_drift
       << " % within 1 %, " << unreachable_drift << " unreachable\n  no drifting: median "
       << 100 * plain.median << " %, " << 100 * within_plain
       << " % within 1 %, " << unreachable_plain << " unreachable of " << q.size() << "\n  drifting, polished: "
       << polished.str() << "; " << 100 * within_polished << " % within 1 %");
  CHECK(q.size() >= 40);
  CHECK(unreachable_drift == 0);
  CHECK(with_drift.median < 0.005);
  CHECK(within_drift >= 0.75);
  CHECK(with_drift.min_signed > -0.002);
  CHECK(unreachable_plain > 0);  // what drifting is for
  CHECK(unreachable_polished == 0);
  CHECK(polished.mean <= with_drift.mean);
  CHECK(within_polished >= within_drift);
  CHECK(polished.min_signed > -0.002);
}
