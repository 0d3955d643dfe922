// The ensemble's products against exact answers (docs/ensembles.md):
// - identical members give the deterministic products exactly (robust t* = t*, statistic = V);
// - members that are exact case 2 (a uniform tidal current) shifted in phase give mean V,
//   spread, p90, worst and the probability maps of the exact solution's members;
// - the drawn perturbations and the perturbed model forecast are what docs/ensembles.md says.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/solver/value_solver.hpp"
#include "io/stages/ensemble_members.hpp"
#include "planners/derive_products.hpp"
#include "planners/ensemble_products.hpp"
#include "tests/support/exact_solutions.hpp"
#include "tests/support/fixtures.hpp"

using namespace tideplan;

namespace {

constexpr double kW0 = 0.6, kWy = 0.2, kPeriod = 44712, kHorizon = 12 * 3600.0, kStep = 600, kR = 1.0;
const TargetDisc kTarget{8000, 5000, 100};
// The members' tidal phase errors: member k's current at t is the central one at t - phase.
const std::vector<double> kPhases{-1800, -900, 0, 600, 1500};

std::pair<double, double> tide(double t) { return {kW0 * std::sin(2 * std::numbers::pi * t / kPeriod), kWy}; }

// Exact least time (case 2, tests/support/exact_solutions.hpp) for a tide late by `phase`:
// the central tide's at t - phase; +inf when the target cannot be reached by `horizon`.
double exact_V(double phase, double t, double x, double y, double horizon = kHorizon) {
  static const test::TideUniform tide{kW0, kPeriod, kWy};
  return test::exact_tide_uniform(tide, t - phase, x, y, kTarget.x_m, kTarget.y_m, kTarget.radius_m, kR, horizon - t);
}

struct Members {
  DepartureWindow window = DepartureWindow::from_duration(0, kHorizon, kStep, 0);
  std::vector<FlowField> flows;
  std::vector<std::vector<ValueFunction>> values;
  Members() {
    for (double phase : kPhases) {
      flows.push_back(test::uniform_flow(101, 101, 100.0, test::every(kStep, kHorizon),
                                         [&](double t) { return tide(t - phase); }));
      values.push_back({solve_value_function(flows.back(), kTarget, kR, window, SolverSettings{})});
    }
  }
  std::vector<const ValueFunction*> main() const {
    std::vector<const ValueFunction*> out;
    for (const auto& v : values) out.push_back(&v.front());
    return out;
  }
};
const Members& members() {
  static const Members m;
  return m;
}

DeriveRequest request() {
  DeriveRequest r;
  r.vehicle_name = "auv";
  r.speed_mps = kR;
  return r;
}

}  // namespace

TEST_CASE("identical members give the deterministic products exactly", "[ensemble]") {
  const Members& m = members();
  const std::size_t central = 2;  // phase 0
  const ValueFunction& V = m.values[central].front();
  std::vector<DeriveNote> notes;
  DerivedProducts out = derive_products(request(), m.values[central], m.flows[central], kTarget, notes);
  const std::vector<EnsembleMember> same(3, EnsembleMember{&m.values[central], &m.flows[central]});
  for (MemberStatistic statistic : {MemberStatistic::mean, MemberStatistic::p90, MemberStatistic::worst}) {
    DerivedProducts o = out;
    const EnsembleValueStatistics s = derive_ensemble_products(request(), V, kTarget, same, statistic, 20000.0, o);
    std::size_t reachable = 0;
    for (std::size_t q = 0; q < V.seconds.size(); ++q) {
      if (!V.reachable(V.seconds[q])) {
        REQUIRE(std::isnan(s.mean_s[q]));
        REQUIRE(s.arrive_probability[q] == 0.0f);
        continue;
      }
      ++reachable;
      REQUIRE(s.mean_s[q] == V.seconds[q]);
      REQUIRE(s.p90_s[q] == V.seconds[q]);
      REQUIRE(s.worst_s[q] == V.seconds[q]);
      REQUIRE(s.spread_s[q] == 0.0f);
      REQUIRE(s.arrive_probability[q] == 1.0f);
      REQUIRE(s.deadline_probability[q] == (V.departures[q / V.grid.size()] + V.seconds[q] <= 20000.0 ? 1.0f : 0.0f));
    }
    REQUIRE(reachable > 100000);
    const auto& t_star = o.layer("deploy_time")->values;
    const auto& robust = o.layer("robust_deploy_time")->values;
    const auto& v_star = o.layer("time_to_target")->values;
    const auto& robust_v = o.layer("robust_time_to_target")->values;
    const auto& excess = o.layer("central_plan_excess")->values;
    std::size_t cells = 0;
    for (std::size_t p = 0; p < t_star.size(); ++p) {
      REQUIRE(std::isnan(t_star[p]) == std::isnan(robust[p]));
      if (std::isnan(t_star[p])) continue;
      ++cells;
      REQUIRE(robust[p] == t_star[p]);
      REQUIRE(robust_v[p] == v_star[p]);
      REQUIRE(std::fabs(excess[p]) < 1e-3);  // the p90 of identical members is V
    }
    REQUIRE(cells > 9000);
    // The best deployment flown in identical currents: as the central plan says.
    REQUIRE(o.ensemble->plan);
    for (double t : o.ensemble->plan->own_feedback_s) REQUIRE(t == Approx(o.ensemble->plan->central_time_s).epsilon(0.01));
    for (double t : o.ensemble->plan->plan_headings_s) REQUIRE(t == Approx(o.ensemble->plan->central_time_s).epsilon(0.01));
  }
}

TEST_CASE("members shifted in tidal phase: the statistics of the exact solution's members", "[ensemble]") {
  const Members& m = members();
  const EnsembleValueStatistics s = value_statistics(m.main(), 8 * 3600.0);
  const ValueFunction& any = m.values.front().front();
  const PlaneGrid& g = any.grid;
  const std::size_t n = g.size();
  double worst_mean = 0, sum_mean = 0, worst_spread = 0, worst_p90 = 0;
  int compared = 0, probability_checked = 0, probability_wrong = 0, deadline_checked = 0, deadline_wrong = 0;
  for (std::size_t k = 0; k < any.departures.size(); k += 3) {
    const double t = any.departures[k];
    for (int j = 2; j < g.ny; j += 7)
      for (int i = 2; i < g.nx; i += 7) {
        const double x = g.x(i), y = g.y(j);
        if (kTarget.distance_to_centre(x, y) < kTarget.radius_m + 300) continue;
        const std::size_t q = k * n + g.index(i, j);
        std::vector<double> exact, unlimited;
        for (double phase : kPhases) {
          exact.push_back(exact_V(phase, t, x, y));
          unlimited.push_back(exact_V(phase, t, x, y, 3 * kHorizon));
        }
        // The probabilities: where no member's exact arrival (the horizon aside) lies within
        // 10 min of the horizon or the deadline, the solver's front cannot blur the count.
        const auto count_by = [&](double limit, bool& clear) {
          int c = 0;
          clear = true;
          for (std::size_t mm = 0; mm < exact.size(); ++mm) {
            c += t + exact[mm] <= limit;
            clear = clear && std::fabs(t + unlimited[mm] - limit) > 600;
          }
          return static_cast<float>(c) / exact.size();
        };
        bool clear = false;
        const float p = count_by(kHorizon, clear);
        if (clear) ++probability_checked, probability_wrong += s.arrive_probability[q] != p;
        const float pd = count_by(8 * 3600.0, clear);
        if (clear) ++deadline_checked, deadline_wrong += s.deadline_probability[q] != pd;
        // The moments where every member arrives well before the horizon.
        bool all = true;
        for (double v : exact) all = all && std::isfinite(v) && t + v < 0.9 * kHorizon;
        if (!all) continue;
        std::vector<double> sorted = exact;
        std::sort(sorted.begin(), sorted.end());
        double mean = 0, var = 0;
        for (double v : exact) mean += v / exact.size();
        for (double v : exact) var += (v - mean) * (v - mean) / exact.size();
        const double rel = std::fabs(s.mean_s[q] - mean) / mean;
        worst_mean = std::max(worst_mean, rel);
        sum_mean += rel;
        worst_spread = std::max(worst_spread, std::fabs(s.spread_s[q] - std::sqrt(var)));
        worst_p90 = std::max(worst_p90, std::fabs(s.p90_s[q] - sorted[4]) / sorted[4]);  // ceil(0.9 * 5) = 5th
        REQUIRE(s.worst_s[q] == Approx(sorted.back()).epsilon(0.01).margin(30));
        ++compared;
      }
  }
  INFO("compared " << compared << ", mean error " << 100 * sum_mean / compared << " %, worst " << 100 * worst_mean
                   << " %, spread worst " << worst_spread << " s, p90 worst " << 100 * worst_p90 << " %; probability "
                   << probability_wrong << " of " << probability_checked << " wrong, deadline " << deadline_wrong
                   << " of " << deadline_checked);
  REQUIRE(compared > 2000);
  REQUIRE(sum_mean / compared < 0.002);  // the solver's own error at 101 points (docs/benchmarks.md)
  REQUIRE(worst_mean < 0.02);
  REQUIRE(worst_spread < 30);
  REQUIRE(worst_p90 < 0.02);
  REQUIRE(probability_checked > 3000);
  REQUIRE(probability_wrong == 0);
  REQUIRE(deadline_checked > 3000);
  REQUIRE(deadline_wrong == 0);
}

TEST_CASE("the robust departure minimises the mean of the exact members' V", "[ensemble]") {
  const Members& m = members();
  const ValueFunction& central = m.values[2].front();
  // Deployment from the western strip, 6 km and more from the target: a plan of an hour or two.
  DeriveRequest r = request();
  r.candidate.assign(central.grid.size(), 0);
  for (int j = 0; j < central.grid.ny; ++j)
    for (int i = 0; i < central.grid.nx; ++i) r.candidate[central.grid.index(i, j)] = central.grid.x(i) <= 2000;
  std::vector<DeriveNote> notes;
  DerivedProducts out = derive_products(r, m.values[2], m.flows[2], kTarget, notes);
  std::vector<EnsembleMember> all;
  for (std::size_t k = 0; k < m.values.size(); ++k) all.push_back({&m.values[k], &m.flows[k]});
  derive_ensemble_products(r, central, kTarget, all, MemberStatistic::mean, std::nullopt, out);
  const auto& robust_v = out.layer("robust_time_to_target")->values;
  const PlaneGrid& g = central.grid;
  int compared = 0;
  double worst = 0;
  for (int j = 5; j < g.ny; j += 15)
    for (int i = 5; i < g.nx; i += 15) {
      const double x = g.x(i), y = g.y(j);
      if (kTarget.distance_to_centre(x, y) < 1000) continue;
      // The exact least mean over departures every 2 min of the window.
      double best = INFINITY;
      for (double t = 0; t <= kHorizon; t += 120) {
        double mean = 0;
        for (double phase : kPhases) mean += exact_V(phase, t, x, y) / kPhases.size();
        best = std::min(best, mean);
      }
      if (!std::isfinite(best) || std::isnan(robust_v[g.index(i, j)])) continue;
      worst = std::max(worst, std::fabs(robust_v[g.index(i, j)] - best) / best);
      ++compared;
    }
  INFO("compared " << compared << ", worst " << 100 * worst << " %");
  REQUIRE(compared > 20);
  REQUIRE(worst < 0.01);

  // The central best deployment flown in each member: steered by the member's own V it takes
  // the member's exact least time; on the central plan's headings, in the central member
  // itself, the central V; in the others longer, never shorter, than the member's least time.
  REQUIRE(out.ensemble->plan);
  const PlanUnderMembers& plan = *out.ensemble->plan;
  for (std::size_t k = 0; k < kPhases.size(); ++k) {
    const double exact = exact_V(kPhases[k], plan.departure, plan.x_m, plan.y_m);
    INFO("member " << k + 1 << ": exact " << exact << " s, own " << plan.own_feedback_s[k] << " s, headings "
                   << plan.plan_headings_s[k] << " s");
    REQUIRE(plan.own_feedback_s[k] == Approx(exact).epsilon(0.01));
    REQUIRE(std::isfinite(plan.plan_headings_s[k]));  // open water: every member arrives
    REQUIRE(plan.plan_headings_s[k] >= 0.99 * exact);
  }
  REQUIRE(plan.plan_headings_s[2] == Approx(plan.central_time_s).epsilon(0.01));
}

TEST_CASE("drawn members: fixed by seed and member, cut at 2.5 sd, of the stated spread", "[ensemble]") {
  EnsembleSpec e;
  e.seed = 7;
  e.phase_sd_s = 900;
  e.amplitude_sd = 0.15;
  e.drift_sd_mps = 0.05;
  const ForecastPerturbation a = draw_member(e, 3), b = draw_member(e, 3), c = draw_member(e, 4);
  REQUIRE(a.phase_s == b.phase_s);
  REQUIRE(a.drift_north_mps == b.drift_north_mps);
  REQUIRE(a.phase_s != c.phase_s);
  double sum = 0, sum2 = 0;
  const int n = 4000;
  for (int k = 1; k <= n; ++k) {
    const ForecastPerturbation p = draw_member(e, k);
    REQUIRE(std::fabs(p.phase_s) <= kPerturbationCutSd * 900);
    REQUIRE(std::fabs(p.amplitude) <= kPerturbationCutSd * 0.15);
    sum += p.phase_s / 900, sum2 += (p.phase_s / 900) * (p.phase_s / 900);
  }
  // A normal cut at 2.5 sd has sd 0.9546 (1 - 2 * 2.5 * phi(2.5) / (1 - 2 * Phi(-2.5)), square-rooted);
  // an uncut one 1, which 2 % tells apart (the sample sd of 4000 draws errs by about 1.1 %).
  REQUIRE(std::fabs(sum / n) < 0.05);
  REQUIRE(std::sqrt(sum2 / n - (sum / n) * (sum / n)) == Approx(0.9546).epsilon(0.02));
}

TEST_CASE("a perturbed model forecast: the tide late by the phase, scaled, with the drift", "[ensemble]") {
  ModelForecast c;
  c.grid.rows = 1;
  c.grid.cols = 2;
  const double P = 44712, k = 2 * std::numbers::pi / P;
  for (double t = 0; t <= 86400; t += 600) c.times.push_back(t);
  c.state.append_times(c.times.size(), 2);
  for (std::size_t n = 0; n < c.times.size(); ++n) {
    c.state.east_mps[2 * n] = static_cast<float>(std::sin(k * c.times[n]));
    c.state.north_mps[2 * n] = 0.2f;
    c.state.water_level_m[2 * n] = c.state.water_level_m[2 * n + 1] = static_cast<float>(0.5 + std::cos(k * c.times[n]));
    c.state.wet[2 * n] = 1;  // cell 1 stays dry
  }
  const ForecastPerturbation p{900, 0.1, 0.05, -0.02};
  const ModelForecast m = perturbed_forecast(c, p, 3600, 80000);
  REQUIRE(m.times.front() == 3600);
  REQUIRE(m.times.back() == 80400);  // the first time at or after the end
  double level_mean = 0;
  for (double t : c.times) level_mean += (0.5 + std::cos(k * t)) / c.times.size();
  for (std::size_t n = 0; n < m.times.size(); ++n) {
    const double s = m.times[n] - 900;  // between two forecast times: linear interpolation error only
    REQUIRE(m.state.east_mps[2 * n] == Approx(1.1 * std::sin(k * s) + 0.05).margin(2e-3));
    REQUIRE(m.state.north_mps[2 * n] == Approx(1.1 * 0.2 - 0.02).margin(1e-6));
    REQUIRE(m.state.water_level_m[2 * n] == Approx(level_mean + 1.1 * (0.5 + std::cos(k * s) - level_mean)).margin(2e-3));
    REQUIRE(m.state.east_mps[2 * n + 1] == 0.0f);  // no current where dry, drift or not
    REQUIRE(m.state.wet[2 * n + 1] == 0);
  }
}
