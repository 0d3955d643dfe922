#pragma once
// The departure times at which the value function is wanted, and the horizon: the latest time
// by which the target must be reached (V = unreachable beyond it).
#include <cmath>
#include <utility>
#include <vector>

#include "core/clock.hpp"

namespace tideplan {

// An interval of allowed departure times [first, last], UTC seconds.
using DepartureInterval = std::pair<UtcSeconds, UtcSeconds>;

struct DepartureWindow {
  UtcSeconds start = 0;
  double step_s = 600;
  int count = 1;            // departures start, start + step, ..., start + (count-1) step
  UtcSeconds horizon_end = 0;  // >= last departure
  // En-route layers per departure step (en_route_times): 1 where the departures are already as
  // close as the march's own steps (a mission's stages).
  int en_route_per_step = 3;

  UtcSeconds departure(int k) const { return start + k * step_s; }
  UtcSeconds last_departure() const { return departure(count - 1); }
  std::vector<UtcSeconds> departures() const {
    std::vector<UtcSeconds> out(count);
    for (int k = 0; k < count; ++k) out[k] = departure(k);
    return out;
  }
  // En-route times: en_route_per_step - 1 between consecutive departures and en_route_per_step
  // per step after the last departure, before the horizon, evenly spaced. No plan leaves then,
  // but a path under way is steered by V there (a value function keeps those layers): read
  // linearly in time across a whole departure step of 10 minutes, V misled paths where a drying
  // bank floods and opens a way within minutes (docs/planners.md). None for a single departure.
  std::vector<UtcSeconds> en_route_times() const {
    std::vector<UtcSeconds> out;
    if (count < 2) return out;
    const double h = step_s / en_route_per_step;
    for (int k = 0; k + 1 < count; ++k)
      for (int m = 1; m < en_route_per_step; ++m) out.push_back(departure(k) + m * h);
    for (int m = 1; last_departure() + m * h < horizon_end - 1e-3; ++m) out.push_back(last_departure() + m * h);
    return out;
  }
  // The window [start, start + duration] sampled every step (both ends included when the
  // duration is a multiple of the step), reaching the target by start + duration + margin.
  static DepartureWindow from_duration(UtcSeconds start, double duration_s, double step_s,
                                       double arrival_margin_s) {
    DepartureWindow w;
    w.start = start;
    w.step_s = step_s;
    w.count = static_cast<int>(std::floor(duration_s / step_s + 1e-9)) + 1;
    w.horizon_end = start + duration_s + arrival_margin_s;
    return w;
  }
};

}  // namespace tideplan
