#include "core/solver/mission_solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "core/solver/stage_target_value.hpp"

namespace tideplan {

double mission_step_s(const DepartureWindow& launch, double internal_step_s) {
  const int n = std::max(1, static_cast<int>(std::ceil(launch.step_s / internal_step_s - 1e-9)));
  for (int d = 1; d <= n; ++d)  // the coarsest divisor step within kMissionStepS
    if (n % d == 0 && launch.step_s / d <= kMissionStepS + 1e-9) return launch.step_s / d;
  return launch.step_s / n;
}

// The stages' departures are as close as the march's own steps (mission_step_s): no en-route
// layers between them.
DepartureWindow mission_launch_window(const DepartureWindow& launch, double step_s) {
  DepartureWindow w = DepartureWindow::from_duration(launch.start, launch.last_departure() - launch.start, step_s,
                                                     launch.horizon_end - launch.last_departure());
  w.en_route_per_step = 1;
  return w;
}

DepartureWindow later_stage_window(const DepartureWindow& launch, double step_s) {
  DepartureWindow w = DepartureWindow::from_duration(launch.start, launch.horizon_end - launch.start, step_s, 0);
  w.en_route_per_step = 1;
  return w;
}

namespace {

// Both stage windows for this flow, speed and launch window.
std::pair<DepartureWindow, DepartureWindow> stage_windows(const FlowField& flow, double speed_mps,
                                                          const DepartureWindow& launch,
                                                          const SolverSettings& settings) {
  const double step = mission_step_s(launch, internal_step_s(flow, speed_mps, launch, settings));
  return {mission_launch_window(launch, step), later_stage_window(launch, step)};
}

}  // namespace

TargetValue within_arrival_window(TargetValue g, const ArrivalWindow& window, bool may_wait, double M) {
  return [g = std::move(g), window, may_wait, M](UtcSeconds t) {
    if (t > window.end + 1e-6) return M;
    if (t < window.start) {
      if (!may_wait) return M;
      const double rest = g ? g(window.start) : 0.0;
      return rest < M ? (window.start - t) + rest : M;
    }
    return g ? g(t) : 0.0;
  };
}

TargetValue recovery_value(const ArrivalWindow& window, bool may_wait, double M) {
  return within_arrival_window({}, window, may_wait, M);
}

namespace {

// The stage's departures from `w.start` every `w.step_s` up to the last arrival on its disc
// that the mission can use, with the horizon at the end of the mission for that arrival. The
// solver's value for "not in time" is the time left to its horizon; with the horizon there, V
// stays continuous across the edge of what can still make it (with the mission's horizon,
// nodes that miss the stage's deadline would hold the time to that horizon next to nodes that
// make it, and interpolation between them would be neither). Later departures are unreachable.
DepartureWindow until_deadline(const DepartureWindow& w, UtcSeconds last_arrival, UtcSeconds mission_end) {
  DepartureWindow out = w;
  out.horizon_end = std::min(w.horizon_end, mission_end);
  const UtcSeconds last = std::min(out.horizon_end, last_arrival);
  out.count = std::min(w.count, static_cast<int>(std::floor((last - w.start) / w.step_s + 1e-9)) + 1);
  return out;
}

// V on `full`'s departures: the solve on `solved` (its first departures), M after them.
ValueFunction padded(ValueFunction v, const DepartureWindow& full) {
  const std::size_t layer = v.grid.size();
  v.departures = full.departures();
  v.seconds.resize(layer * full.count, static_cast<float>(v.unreachable_s));
  v.horizon_end = full.horizon_end;
  return v;
}

// The latest arrival on stage k's disc from which the rest of the mission can go on: the last
// departure of the next stage reachable from the site, less the survey; -inf when none is.
UtcSeconds last_useful_arrival(const TargetValue& g, const ValueFunction& next, double survey_s) {
  for (std::size_t j = next.departures.size(); j-- > 0;) {
    const UtcSeconds a = next.departures[j] - survey_s;
    if (g(a) < next.unreachable_s) return a;
  }
  return -std::numeric_limits<double>::infinity();
}

// Stage V on the departures of `w`, arrivals on the disc up to `last_arrival` (g = M after it);
// M: the mission's unreachable value, the same in every stage (a stage's own horizon is shorter).
ValueFunction solve_stage(const FlowField& flow, const TargetDisc& disc, double speed_mps, const DepartureWindow& w,
                          UtcSeconds last_arrival, double M, const SolverSettings& settings, const ProgressFn& progress,
                          const TargetValue& g) {
  const bool possible = last_arrival >= w.start && g(last_arrival) < M;
  const DepartureWindow solved =
      possible ? until_deadline(w, last_arrival, last_arrival + g(last_arrival)) : DepartureWindow{};
  if (!possible || solved.count < 1) {
    // Nothing can make the deadline: V = M at every departure.
    ValueFunction v;
    v.grid = flow.grid;
    v.speed_mps = speed_mps;
    v.unreachable_s = M;
    if (progress) progress(1.0);
    return padded(std::move(v), w);
  }
  SolverSettings s = settings;
  s.unreachable_s = M;
  return padded(solve_value_function(flow, disc, speed_mps, solved, s, progress, nullptr, g), w);
}

}  // namespace

std::vector<ValueFunction> solve_mission(const FlowField& flow, const Mission& mission, double speed_mps,
                                         const DepartureWindow& launch, const SolverSettings& settings,
                                         const ProgressFn& progress) {
  const std::size_t stages = mission.sites.size() + 1;
  const auto [first, later] = stage_windows(flow, speed_mps, launch, settings);
  const double M = unreachable_value_for(launch, settings);
  std::vector<ValueFunction> V(stages);
  auto stage_progress = [&](std::size_t done) -> ProgressFn {
    if (!progress) return {};
    return [&progress, done, stages](double f) { progress((double(done) + f) / double(stages)); };
  };
  // The last stage first: to the recovery area, arrivals inside its window.
  const std::size_t last = stages - 1;
  V[last] = solve_stage(flow, mission.recovery, speed_mps, last == 0 ? first : later, mission.recovery_window.end, M,
                        settings, stage_progress(0), recovery_value(mission.recovery_window, mission.wait_for_recovery, M));
  for (std::size_t k = last; k-- > 0;) {
    const SurveySite& site = mission.sites[k];
    const ValueFunction& next = V[k + 1];
    TargetValue g = within_arrival_window(stage_target_value(next, site.disc.x_m, site.disc.y_m, site.survey_s, site.may_wait),
                                          site.arrive, site.may_wait, M);
    const UtcSeconds deadline = std::min(site.arrive.end, last_useful_arrival(g, next, site.survey_s));
    V[k] = solve_stage(flow, site.disc, speed_mps, k == 0 ? first : later, deadline, M, settings, stage_progress(last - k),
                       g);
  }
  return V;
}

std::vector<ValueFunction> solve_greedy_legs(const FlowField& flow, const Mission& mission, double speed_mps,
                                             const DepartureWindow& launch, const SolverSettings& settings,
                                             const ProgressFn& progress) {
  const auto [first, later] = stage_windows(flow, speed_mps, launch, settings);
  SolverSettings s = settings;
  s.unreachable_s = unreachable_value_for(launch, settings);  // the mission's M, as in solve_mission
  std::vector<ValueFunction> legs;
  const std::size_t n = mission.sites.size();
  for (std::size_t k = 0; k < n; ++k) {
    ProgressFn leg_progress;
    if (progress) leg_progress = [&progress, k, n](double f) { progress((double(k) + f) / double(n)); };
    legs.push_back(solve_value_function(flow, mission.sites[k].disc, speed_mps, k == 0 ? first : later, s, leg_progress));
  }
  return legs;
}

}  // namespace tideplan
