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

  UtcSeconds departure(int k) const { return start + k * step_s; }
  UtcSeconds last_departure() const { return departure(count - 1); }
  std::vector<UtcSeconds> departures() const {
    std::vector<UtcSeconds> out(count);
    for (int k = 0; k < count; ++k) out[k] = departure(k);
    return out;
  }
  // En-route times: every step after the last departure, before the horizon. No plan leaves
  // then, but a path that left inside the window is still under way and is steered by V
  // there (a value function keeps those layers). None for a single departure.
  std::vector<UtcSeconds> en_route_times() const {
    std::vector<UtcSeconds> out;
    if (count < 2) return out;
    for (int m = 1; last_departure() + m * step_s < horizon_end - 1e-3; ++m) out.push_back(last_departure() + m * step_s);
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
