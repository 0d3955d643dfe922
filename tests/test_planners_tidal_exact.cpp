// Deployment and rendezvous maps against brute-force exact answers for a spatially uniform
// tidal current (case 2 of the reference solutions, copied into tests/support/fixtures.hpp's
// conventions): V(t, x) = min { T : |c - x - W(t, T)| <= r T + R }, W the current's integral.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "core/solver/value_solver.hpp"
#include "planners/departure_choice.hpp"
#include "planners/deployment_maps.hpp"
#include "planners/rendezvous.hpp"
#include "tests/support/fixtures.hpp"

using namespace tideplan;

namespace {

constexpr double kW0 = 0.6, kWy = 0.2, kPeriod = 44712, kHorizon = 12 * 3600.0, kStep = 600;
const TargetDisc kTarget{8000, 5000, 100};

std::pair<double, double> tide(double t) { return {kW0 * std::sin(2 * std::numbers::pi * t / kPeriod), kWy}; }

// Exact least time from (t, x, y), +inf when the target cannot be reached by the horizon.
// f(T) = |c - x - W| - r T - R falls at most (r + max |w|) per second, so stepping by
// f / (r + max |w|) never steps over its first root.
double exact_V(double t, double x, double y, double r) {
  const double wmax = std::hypot(kW0, kWy), k = 2 * std::numbers::pi / kPeriod;
  double T = 0;
  for (int it = 0; it < 100000; ++it) {
    const double Wx = kW0 / k * (std::cos(k * t) - std::cos(k * (t + T))), Wy = kWy * T;
    const double f = std::hypot(kTarget.x_m - x - Wx, kTarget.y_m - y - Wy) - r * T - kTarget.radius_m;
    if (f <= 1e-4) return t + T <= kHorizon ? T : INFINITY;
    T += f / (r + wmax);
    if (t + T > kHorizon) return INFINITY;
  }
  return INFINITY;
}

struct Fixture {
  FlowField flow;
  DepartureWindow window = DepartureWindow::from_duration(0, kHorizon, kStep, 0);
  Fixture() {
    std::vector<double> times;
    for (double t = 0; t <= kHorizon + 1e-9; t += kStep) times.push_back(t);
    flow = test::uniform_flow(101, 101, 100.0, times, tide);
  }
  // Solved on first use: each test case is its own process under CTest.
  const ValueFunction& speed(double r) {
    auto& v = r == 1.0 ? fast_ : slow_;
    if (v.seconds.empty()) v = solve_value_function(flow, kTarget, r, window, SolverSettings{});
    return v;
  }
  ValueFunction fast_, slow_;
};
Fixture& fixture() {
  static Fixture f;
  return f;
}

// Sample cells: every 5th node, 1 km inside the grid's edges (the exact answer's optimal
// paths may leave a bounded domain; the solver's cannot) and 3 km from the disc (the
// solver's error is about a quarter cell's travel time, 1 % of V from there on).
std::vector<std::pair<int, int>> sample_cells() {
  std::vector<std::pair<int, int>> out;
  for (int j = 10; j <= 90; j += 5)
    for (int i = 10; i <= 90; i += 5)
      if (kTarget.distance_to_centre(100.0 * i, 100.0 * j) > 3000) out.push_back({i, j});
  return out;
}

}  // namespace

TEST_CASE("case 2: t*, time to target and arrival time agree with the exact brute force") {
  Fixture& f = fixture();
  const ValueFunction& fast_v = f.speed(1.0);
  const ValueSampler value(fast_v);
  const CurrentSampler current(f.flow);
  DeploymentOptions opt;
  const DeploymentMaps m = deployment_maps(value, current, kTarget, opt);
  const PlaneGrid& g = f.flow.grid;
  double refined_error = 0, layer_error = 0, worst_v = 0, worst_t = 0;
  int compared = 0, distinct_cells = 0;
  for (const auto& [i, j] : sample_cells()) {
    const double x = g.x(i), y = g.y(j);
    std::vector<double> ts, vs;
    double vmin = INFINITY, tmin = 0;
    for (double t = 0; t <= kHorizon; t += 60) {
      ts.push_back(t);
      vs.push_back(exact_V(t, x, y, 1.0));
      if (vs.back() < vmin) vmin = vs.back(), tmin = t;
    }
    // t* is well defined where the departures within 0.5 % of the optimum form one interval
    // reaching at most 50 min either side (tidal minima are often flat or double, and then any
    // of them is as good: the regret check below holds everywhere).
    int pieces = 0;
    double width = 0;
    for (std::size_t k = 0; k < ts.size(); ++k) {
      const bool in = vs[k] <= 1.005 * vmin;
      if (in && (k == 0 || !(vs[k - 1] <= 1.005 * vmin))) ++pieces;
      if (in) width = std::max(width, std::fabs(ts[k] - tmin));
    }
    const bool distinct = pieces == 1 && width <= 3000;
    // Departures whose V ties with the least (docs/planners.md): the earliest of them wins.
    double t_tie = tmin;
    for (std::size_t k = 0; k < ts.size(); ++k)
      if (vs[k] <= vmin + departure_tie_tolerance_s(vmin)) {
        t_tie = ts[k];
        break;
      }
    const std::size_t p = g.index(i, j);
    INFO("cell (" << x << ", " << y << "): exact t* " << tmin << " V " << vmin);
    if (!std::isfinite(vmin)) {
      CHECK(std::isnan(m.deploy_time[p]));
      continue;
    }
    REQUIRE(std::isfinite(m.deploy_time[p]));
    const double v = m.time_to_target_s[p];
    CHECK(std::fabs(v - vmin) <= 0.01 * vmin);
    worst_v = std::max(worst_v, std::fabs(v - vmin) / vmin);
    // Leaving at the chosen t* costs at most 1 % more than the exact optimum, and the map's
    // arrival is the exact arrival of that departure within 1 %.
    const double v_at = exact_V(m.deploy_time[p], x, y, 1.0);
    CHECK(v_at <= 1.01 * vmin);
    CHECK(std::fabs(m.arrival_time[p] - (m.deploy_time[p] + v_at)) <= 0.01 * vmin);
    if (!distinct) continue;
    ++distinct_cells;
    CHECK(m.deploy_time[p] >= t_tie - kStep);
    CHECK(m.deploy_time[p] <= tmin + kStep);
    // The unrefined choice: the layer of least V.
    int kbest = 0;
    for (std::size_t k = 1; k < fast_v.departures.size(); ++k)
      if (fast_v.at(k, i, j) < fast_v.at(kbest, i, j)) kbest = static_cast<int>(k);
    refined_error += std::fabs(m.deploy_time[p] - tmin);
    layer_error += std::fabs(fast_v.departures[kbest] - tmin);
    ++compared;
    worst_t = std::max(worst_t, std::fabs(m.deploy_time[p] - tmin));
  }
  REQUIRE(distinct_cells > 15);
  WARN("case 2 t*: " << distinct_cells << " cells with a distinct optimum: mean error refined "
                     << refined_error / compared << " s, layers only " << layer_error / compared
                     << " s, worst " << worst_t << " s; worst relative V error " << worst_v);
  CHECK(refined_error < layer_error);
  CHECK(m.paths_lost == 0);
}

TEST_CASE("case 2: the same-departure band and the free-departure t_r agree with the exact brute force") {
  Fixture& f = fixture();
  const ValueFunction& fast_v = f.speed(1.0);
  const ValueSampler fast(fast_v), slow(f.speed(0.8));
  const PlaneGrid& g = f.flow.grid;
  const double t1 = 3600, x1 = 2000, y1 = 3000, band = 900;
  const auto V1 = leader_time_to_target(fast, {t1, x1, y1});
  REQUIRE(V1);
  const double V1x = exact_V(t1, x1, y1, 1.0);
  CHECK(std::fabs(*V1 - V1x) <= 0.01 * V1x);
  const double A1 = t1 + *V1, A1x = t1 + V1x;
  const DepartureChoice choice(fast_v.departures, {});

  SECTION("same departure, same speed: the band |V(t1, x) - V1| <= eps") {
    const RendezvousMaps m = rendezvous_maps(fast, choice, t1, A1, band);
    int decided = 0;
    for (int j = 0; j <= 100; j += 4)
      for (int i = 0; i <= 100; i += 4) {
        const double v = exact_V(t1, g.x(i), g.y(j), 1.0);
        if (!std::isfinite(v)) continue;
        const double d = v - V1x;
        if (std::fabs(std::fabs(d) - band) <= 0.01 * (v + V1x)) continue;  // within the tolerance of the edge
        INFO("cell (" << g.x(i) << ", " << g.y(j) << "): exact mismatch " << d);
        CHECK(m.band[g.index(i, j)] == (std::fabs(d) <= band ? 1 : 0));
        CHECK(std::fabs(m.same_departure_mismatch_s[g.index(i, j)] - d) <= 0.01 * (v + V1x));
        ++decided;
      }
    CHECK(decided > 300);
  }

  SECTION("free departure, a slower second vehicle: t_r and its residual") {
    const RendezvousMaps m = rendezvous_maps(slow, choice, t1, A1, band);
    int matched = 0, unmatched = 0;
    double worst = 0;
    for (const auto& [i, j] : sample_cells()) {
      const double x = g.x(i), y = g.y(j);
      // Exact arrival a(t) = t + V(t, x) on a fine scan; the earliest t with a(t) = A1.
      double tr = NAN, best_gap = INFINITY, prev_t = 0, prev_a = NAN;
      for (double t = 0; t <= kHorizon; t += 60) {
        const double a = t + exact_V(t, x, y, 0.8);
        if (std::isfinite(a)) best_gap = std::min(best_gap, std::fabs(a - A1x));
        if (std::isfinite(a) && std::isfinite(prev_a) && (prev_a - A1x) * (a - A1x) <= 0) {
          double lo = prev_t, hi = t;  // bisection on the exact arrival
          for (int it = 0; it < 40; ++it) {
            const double mid = 0.5 * (lo + hi);
            ((mid + exact_V(mid, x, y, 0.8) - A1x) * (prev_a - A1x) > 0 ? lo : hi) = mid;
          }
          tr = 0.5 * (lo + hi);
          break;
        }
        prev_t = t, prev_a = a;
      }
      const std::size_t p = g.index(i, j);
      INFO("cell (" << x << ", " << y << "): exact t_r " << tr << ", best exact gap " << best_gap);
      if (std::isnan(tr)) {
        // No exact match: the map must not claim one, and its residual is the least gap.
        if (best_gap > 0.02 * A1x - t1 && std::isfinite(best_gap)) {
          CHECK(std::fabs(m.free_residual_s[p]) >= 0.5 * best_gap);
          CHECK(std::fabs(std::fabs(m.free_residual_s[p]) - best_gap) <= 0.01 * V1x + 0.02 * (A1x - t1) + 60);
          ++unmatched;
        }
        continue;
      }
      REQUIRE(std::isfinite(m.free_departure[p]));
      const double vx = exact_V(tr, x, y, 0.8);
      CHECK(std::fabs(m.free_departure[p] - tr) <= kStep);
      // Leaving at the map's t_r, the exact arrival misses A1 by no more than the two value
      // functions' errors: the leader's is under 1 %, the slow follower's reaches 2 % where it
      // stems the 0.2 m/s northward current (the solver's accuracy on this 100 m grid).
      const double miss = m.free_departure[p] + exact_V(m.free_departure[p], x, y, 0.8) - A1x;
      CHECK(std::fabs(miss) <= 0.01 * V1x + 0.02 * vx);
      CHECK(m.free_residual_s[p] == 0);
      worst = std::max(worst, std::fabs(m.free_departure[p] - tr));
      ++matched;
    }
    WARN("case 2 t_r: " << matched << " cells matched (worst t_r error " << worst << " s), " << unmatched
                        << " cells without a match checked");
    CHECK(matched > 20);
  }
}
