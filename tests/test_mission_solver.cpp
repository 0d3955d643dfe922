// Multi-stage missions (core/solver/mission_solver.hpp) against a brute force that shares no
// code with the solver: in the uniform tidal current of exact case 2 every single leg has an
// exact least time, and the best mission is the best choice of the times at which the surveys
// start, enumerated every 20 s.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/solver/mission_solver.hpp"
#include "tests/support/exact_solutions.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/mission_fixtures.hpp"

using namespace tideplan;
using namespace tideplan::test;

namespace {

const TideUniform kTide;
constexpr double kInf = std::numeric_limits<double>::infinity();

FlowField tidal_flow() {
  return uniform_flow(101, 101, 100, every(300, 12 * 3600.0), [](double t) {
    return std::pair{kTide.w0 * std::sin(2 * M_PI * t / kTide.period_s), kTide.wy};
  });
}

// Exact least time of one leg from (x, y) leaving at t into `to`; +inf when not by `by`.
double leg(double t, double x, double y, const TargetDisc& to, double by) {
  if (to.contains(x, y)) return 0;
  const double T = exact_tide_uniform(kTide, t, x, y, to.x_m, to.y_m, to.radius_m, 1.0, by - t);
  return T >= 0 && t + T <= by ? T : kInf;
}

// The brute force: the end of the mission over every choice of survey starts, on a 20 s grid
// of times and at each arrival itself (waiting is allowed at every site), with exact legs;
// backwards over the sites, as a table per site of the best end when leaving it at each time.
// Later legs start at the site's centre, as the stages' values are taken there.
class BruteForce {
 public:
  BruteForce(const Mission& m, double horizon) : m_(m), horizon_(horizon), best_(m.sites.size()) {
    const int n = static_cast<int>(horizon / kStep) + 1;
    for (std::size_t k = m.sites.size(); k-- > 0;) {
      std::vector<double>& b = best_[k];
      b.assign(n + 1, kInf);
      for (int i = n - 1; i >= 0; --i) {
        const double start = i * kStep;
        const bool allowed = start >= m.sites[k].arrive.start && start <= m.sites[k].arrive.end;
        b[i] = std::min(b[i + 1], allowed ? leave(k, start + m.sites[k].survey_s) : kInf);
      }
    }
  }
  // The least mission time from (x, y) leaving at t0; +inf when no plan meets the windows.
  double mission_time(double t0, double x, double y) const {
    const double T = leg(t0, x, y, m_.sites.front().disc, horizon_);
    return std::isfinite(T) ? arrive(0, t0 + T) - t0 : kInf;
  }

 private:
  static constexpr double kStep = 20;
  // The end of the mission when leaving site k at time d.
  double leave(std::size_t k, double d) const {
    const TargetDisc& from = m_.sites[k].disc;
    if (k + 1 == m_.sites.size()) {
      const double T = leg(d, from.x_m, from.y_m, m_.recovery, horizon_);
      if (!std::isfinite(T) || d + T > m_.recovery_window.end) return kInf;
      return std::max(d + T, m_.recovery_window.start);
    }
    const double T = leg(d, from.x_m, from.y_m, m_.sites[k + 1].disc, horizon_);
    return std::isfinite(T) ? arrive(k + 1, d + T) : kInf;
  }
  // The end of the mission when arriving at site k at time a: start the survey at once (or at
  // the window's start), or at any later time of the grid.
  double arrive(std::size_t k, double a) const {
    const SurveySite& site = m_.sites[k];
    if (a > site.arrive.end) return kInf;
    const double start = std::max(a, site.arrive.start);
    const std::size_t i = std::min(best_[k].size() - 1, static_cast<std::size_t>(std::ceil(start / kStep)));
    return std::min(leave(k, start + site.survey_s), best_[k][i]);
  }
  const Mission& m_;
  double horizon_;
  std::vector<std::vector<double>> best_;
};

}  // namespace

TEST_CASE("a mission with two surveys and a recovery window equals the best choice of survey times") {
  const FlowField flow = tidal_flow();
  const Mission m = two_survey_mission();
  const DepartureWindow launch = DepartureWindow::from_duration(0, 3 * 3600, 600, 6 * 3600);
  const std::vector<ValueFunction> V = solve_mission(flow, m, 1.0, launch, SolverSettings{});
  REQUIRE(V.size() == 3);
  // Finer than the launch window's 10 min where the solver's internal step allows (here it is
  // 5 min): over the launch window, then to the horizon.
  const double step = V[0].departures[1] - V[0].departures[0];
  REQUIRE(step == Approx(mission_step_s(launch, internal_step_s(flow, 1.0, launch, SolverSettings{}))));
  REQUIRE(step == Approx(300));
  REQUIRE(std::fmod(launch.step_s, step) == Approx(0).margin(1e-6));
  REQUIRE(V[0].departures.back() == Approx(launch.last_departure()));
  REQUIRE(V[2].departures.back() == Approx(launch.horizon_end));

  const BruteForce brute(m, launch.horizon_end);
  // The stages' values are known at their departures: the last departure before a deadline
  // may fall up to a step short of it at each of the two survey sites. And the solver's own
  // error (0.06 % mean, a few minutes over the mission) lets it make a deadline that the exact
  // legs miss by less than one of the scenario's departure steps.
  Mission earlier = m, later = m;
  earlier.recovery_window.end -= 2 * step;
  later.recovery_window.end += launch.step_s;
  const BruteForce margin(earlier, launch.horizon_end), slack(later, launch.horizon_end);
  std::size_t compared = 0, unreachable_both = 0, lost_at_deadline = 0, made_at_deadline = 0;
  double sum_rel = 0, worst_s = 0;
  const std::size_t every_30_min = static_cast<std::size_t>(std::lround(1800 / step));
  for (std::size_t k = 0; k < V[0].departures.size(); k += every_30_min)
    for (int j = 5; j < 101; j += 15)
      for (int i = 5; i < 101; i += 15) {
        const double t0 = V[0].departures[k], x = V[0].grid.x(i), y = V[0].grid.y(j);
        const double want = brute.mission_time(t0, x, y);
        const double v = V[0].at(k, i, j);
        INFO("launch at +" << t0 << " s from (" << x << ", " << y << "): V " << v << " s, brute force " << want << " s");
        if (!std::isfinite(want)) {
          // Only a launch whose every plan misses the recovery window may be unreachable.
          if (V[0].reachable(v)) {
            CHECK(std::isfinite(slack.mission_time(t0, x, y)));
            ++made_at_deadline;
          } else {
            ++unreachable_both;
          }
          continue;
        }
        if (!V[0].reachable(v) && !std::isfinite(margin.mission_time(t0, x, y))) {
          ++lost_at_deadline;
          continue;
        }
        REQUIRE(V[0].reachable(v));
        sum_rel += std::fabs(v - want) / want;
        worst_s = std::max(worst_s, std::fabs(v - want));
        ++compared;
      }
  INFO(compared << " launches compared, " << unreachable_both << " unreachable in both, " << lost_at_deadline
                << " within two steps (" << 2 * step << " s) of the deadline and unreachable, " << made_at_deadline
                << " within " << launch.step_s << " s past it and reachable; mean relative difference " << sum_rel / compared << ", worst "
                << worst_s << " s");
  CHECK(compared > 200);
  CHECK(unreachable_both > 10);
  CHECK(lost_at_deadline < compared / 20);
  CHECK(made_at_deadline < compared / 20);
  CHECK(sum_rel / compared < 0.002);
  // Within one step of the scenario's departures (the stages' values are linear in time
  // between layers, across the kinks where waiting for a window starts or stops paying).
  CHECK(worst_s < launch.step_s);
}
