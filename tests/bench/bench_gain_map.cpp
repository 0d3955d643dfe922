// Times the velocity-gain map (one optimal path per reachable cell) on a Sado-sized grid of
// about 60 000 cells: a spatially varying tidal current around an island. Prints one JSON line.
#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <numbers>

#include "core/solver/value_solver.hpp"
#include "planners/deployment_maps.hpp"

using namespace tideplan;

int main() {
  const int n = 245;  // 60 025 cells at 100 m
  const double h = 100, period = 44712;
  FlowField flow;
  flow.grid = {n, n, 0.0, 0.0, h, h};
  for (double t = 0; t <= 9 * 3600.0 + 1e-9; t += 600) flow.times.push_back(t);
  const std::size_t cells = flow.grid.size();
  flow.u_mps.resize(cells * flow.times.size());
  flow.v_mps.resize(cells * flow.times.size());
  flow.obstacle.assign(cells * flow.times.size(), 0);
  const double ix = 9000, iy = 14000, ir = 1500;  // the island
  for (std::size_t k = 0; k < flow.times.size(); ++k) {
    const double tide = std::sin(2 * std::numbers::pi * flow.times[k] / period);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double x = flow.grid.x(i), y = flow.grid.y(j);
        const std::size_t p = flow.at(k, i, j);
        flow.u_mps[p] = static_cast<float>(0.6 * tide * (0.5 + 0.5 * std::sin(y / 4000.0)));
        flow.v_mps[p] = static_cast<float>(0.2 * std::cos(x / 5000.0));
        flow.obstacle[p] = std::hypot(x - ix, y - iy) <= ir;
      }
  }
  const TargetDisc target{14000, 11000, 100};
  const DepartureWindow window = DepartureWindow::from_duration(0, 3 * 3600.0, 600, 6 * 3600.0);
  const auto s0 = std::chrono::steady_clock::now();
  const ValueFunction V = solve_value_function(flow, target, 1.0, window, SolverSettings{});
  const double solve_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count();

  const ValueSampler value(V);
  const CurrentSampler current(flow);
  DeploymentOptions opt;
  if (const char* e = std::getenv("GAIN_STEP")) opt.gain_step_length_m = std::atof(e);
  // CPU time too: on a shared machine the wall time says more about the neighbours.
  const std::clock_t c0 = std::clock();
  const DeploymentMaps m = deployment_maps(value, current, target, opt);
  const double cpu_s = double(std::clock() - c0) / CLOCKS_PER_SEC;
  double gain_sum = 0;
  std::size_t gains = 0, negative = 0;
  for (float g : m.velocity_gain)
    if (std::isfinite(g)) gain_sum += g, ++gains, negative += g < 0;
  std::printf(
      "{\"bench\": \"gain_map\", \"cells\": %zu, \"reachable_cells\": %zu, \"paths_lost\": %zu, "
      "\"threads\": %d, \"gain_map_s\": %.3f, \"maps_cpu_s\": %.3f, \"us_per_path\": %.1f, \"mean_gain\": %.4f, "
      "\"negative_gain_cells\": %zu, \"solve_s\": %.2f, \"departures\": %d}\n",
      cells, m.reachable_cells, m.paths_lost, omp_get_max_threads(), m.gain_seconds, cpu_s,
      1e6 * m.gain_seconds / std::max<std::size_t>(1, m.reachable_cells), gains ? gain_sum / gains : 0.0,
      negative, solve_s, window.count);
  return 0;
}
