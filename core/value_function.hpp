#pragma once
// V(t, x): the least time (s) to reach the target disc when leaving x at departure time t,
// for one vehicle speed. Cells where the target cannot be reached by the horizon, and
// obstacles, hold the unreachable value M.
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/clock.hpp"
#include "core/grid/plane_grid.hpp"
#include "core/running_cost.hpp"

namespace tideplan {

struct ValueFunction {
  PlaneGrid grid;
  std::vector<UtcSeconds> departures;
  double speed_mps = 1;
  double unreachable_s = 0;  // M
  // What V measures: with no candidate speeds (the default) the least time at speed_mps, s;
  // otherwise the least running cost with the vehicle choosing its speed among cost's
  // (core/running_cost.hpp), in cost.unit, which `seconds` and M then hold.
  RunningCost cost;
  bool chooses_speed() const { return !cost.speeds_mps.empty(); }
  UtcSeconds horizon_end = 0;
  std::vector<float> seconds;  // [departure][y][x]
  // V en route, ascending: between the departures and after the last
  // (DepartureWindow::en_route_times). No product departs then; trajectories under way are steered by these
  // layers too (without those after the window the last departure's V, hours stale, would steer
  // them; without those between, V read across a departure step). May be empty.
  std::vector<UtcSeconds> en_route_times;
  std::vector<float> en_route_seconds;  // [time][y][x]
  // The shore points' values (core/solver/shore_points.hpp) at every layer, departures then en
  // route: V where the shoreline crosses grid edge shore_edges[s], for every edge it crosses at
  // some time of the solve. A path along a bank then reads V as the solver did; without
  // them (empty) a value sampler fits the water nodes (core/solver/shore_fit.hpp).
  std::vector<std::uint32_t> shore_edges;  // ascending
  std::vector<float> shore_seconds;        // [layer][shore edge], M where no crossing or unreachable

  std::size_t layer_size() const { return grid.size(); }
  float at(std::size_t k, int i, int j) const { return seconds[k * grid.size() + grid.index(i, j)]; }
  const float* layer(std::size_t k) const { return &seconds[k * grid.size()]; }
  float* layer(std::size_t k) { return &seconds[k * grid.size()]; }
  const float* en_route_layer(std::size_t k) const { return en_route_seconds.data() + k * grid.size(); }
  std::size_t kept_layers() const { return departures.size() + en_route_times.size(); }
  UtcSeconds kept_time(std::size_t k) const {
    return k < departures.size() ? departures[k] : en_route_times[k - departures.size()];
  }
  const float* kept_layer(std::size_t k) const { return k < departures.size() ? layer(k) : en_route_layer(k - departures.size()); }
  // The kept layers (departures, then en route) in order of time.
  std::vector<std::size_t> kept_in_time_order() const {
    std::vector<std::size_t> order;
    std::size_t d = 0, e = 0;
    while (d < departures.size() || e < en_route_times.size())
      if (e == en_route_times.size() || (d < departures.size() && departures[d] < en_route_times[e])) order.push_back(d++);
      else order.push_back(departures.size() + e++);
    return order;
  }
  // Kept layer k's shore points (k counts the departures, then the en-route times).
  const float* shore_layer(std::size_t k) const { return shore_seconds.data() + k * shore_edges.size(); }
  bool reachable(float v) const { return v < 0.5 * unreachable_s; }
};

// Two speeds are the same vehicle's when they agree to 1e-6 m/s: a speed passes through YAML
// text and NetCDF doubles between the scenario and value.nc. The one rule every stage uses.
inline bool same_speed(double a_mps, double b_mps) { return std::fabs(a_mps - b_mps) < 1e-6; }

// The value function of a vehicle speed; nullptr when there is none.
inline const ValueFunction* value_function_for_speed(const std::vector<ValueFunction>& by_speed, double speed_mps) {
  for (const ValueFunction& v : by_speed)
    if (same_speed(v.speed_mps, speed_mps)) return &v;
  return nullptr;
}

}  // namespace tideplan
