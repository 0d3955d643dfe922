#include "planners/deployment_maps.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <limits>

#include "planners/trajectory.hpp"

namespace tideplan {

void velocity_gain_map(const ValueSampler& value, const CurrentSampler& current, const TargetDisc& target,
                       const std::vector<double>& departure, const std::vector<float>& time_to_target_s,
                       double step_length_m, int threads, std::vector<float>& gain,
                       std::vector<float>& path_length_m, std::size_t& lost) {
  const PlaneGrid& g = value.value_function().grid;
  const double r = value.value_function().speed_mps;
  const std::size_t n = g.size();
  gain.assign(n, std::numeric_limits<float>::quiet_NaN());
  path_length_m.assign(n, std::numeric_limits<float>::quiet_NaN());
  TrajectoryOptions opt;
  opt.step_length_m = step_length_m > 0 ? step_length_m : 2 * std::min(g.dx_m, g.dy_m);
  opt.record_points = false;
  opt.midpoint = true;  // a quarter less time than RK4, the gain's 99th percentile 0.0087 instead of 0.0081
  // A polish costs a tenth of a second or more (planners/path_polish.hpp): for the few plans' paths,
  // not for a path from every cell.
  opt.polish = false;
  std::size_t lost_count = 0;
  const int nthreads = threads > 0 ? threads : omp_get_max_threads();
#pragma omp parallel for schedule(dynamic, 16) num_threads(nthreads) reduction(+ : lost_count)
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const std::size_t p = g.index(i, j);
      if (std::isnan(departure[p])) continue;
      const double x = g.x(i), y = g.y(j);
      if (target.contains(x, y)) {
        path_length_m[p] = 0;
        continue;
      }
      const Trajectory tr = optimal_trajectory(value, current, target, departure[p], x, y, opt);
      if (tr.status != TrajectoryStatus::reached) {
        ++lost_count;
        continue;
      }
      path_length_m[p] = static_cast<float>(tr.path_length_m);
      if (time_to_target_s[p] > 0) gain[p] = static_cast<float>(tr.path_length_m / (r * time_to_target_s[p]) - 1.0);
    }
  lost = lost_count;
}

DeploymentMaps deployment_maps(const ValueSampler& value, const CurrentSampler& current,
                               const TargetDisc& target, const DeploymentOptions& options) {
  const ValueFunction& vf = value.value_function();
  const PlaneGrid& g = vf.grid;
  const std::size_t n = g.size();
  DeploymentMaps m;
  m.grid = g;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  m.deploy_time.assign(n, nan);
  m.arrival_time.assign(n, nan);
  m.time_to_target_s.assign(n, std::numeric_limits<float>::quiet_NaN());
  const DepartureChoice choice(vf.departures, options.allowed, vf.horizon_end);
  const double limit = 0.5 * vf.unreachable_s;
  std::size_t reachable = 0;
#pragma omp parallel for schedule(static) reduction(+ : reachable)
  for (std::size_t p = 0; p < n; ++p) {
    const BestDeparture b = choice.best(&vf.seconds[p], n, limit);
    if (!b.found) continue;
    ++reachable;
    m.deploy_time[p] = b.time;
    m.time_to_target_s[p] = static_cast<float>(b.value_s);
    m.arrival_time[p] = b.time + b.value_s;
  }
  m.reachable_cells = reachable;
  if (options.velocity_gain) {
    const auto start = std::chrono::steady_clock::now();
    velocity_gain_map(value, current, target, m.deploy_time, m.time_to_target_s, options.gain_step_length_m,
                      options.threads, m.velocity_gain, m.path_length_m, m.paths_lost);
    m.gain_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  } else {
    m.velocity_gain.assign(n, std::numeric_limits<float>::quiet_NaN());
    m.path_length_m.assign(n, std::numeric_limits<float>::quiet_NaN());
  }
  return m;
}

std::vector<MapLayer> deployment_layers(const DeploymentMaps& m) {
  using enum LayerValues;
  using enum LayerRamp;
  return {
      make_layer("deploy_time", "best departure time t* (least time to target), refined between departure layers", "",
            utc_time, "t*: best departure time", sequential, m.deploy_time),
      make_layer("time_to_target", "least time to the target V(t*, x)", "s", quantity, "time to target V(t*, x)",
            sequential, m.time_to_target_s),
      make_layer("arrival_time", "arrival time t* + V(t*, x)", "", utc_time, "arrival time t* + V", sequential,
            m.arrival_time),
      make_layer("velocity_gain", "velocity gain s / (r V) - 1 of the optimal path from (t*, x)", "1", quantity,
            "velocity gain s / (r V) - 1", diverging, m.velocity_gain),
      make_layer("path_length", "length over ground s of the optimal path from (t*, x)", "m", quantity, "", sequential,
            m.path_length_m),
  };
}

}  // namespace tideplan
