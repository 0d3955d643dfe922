#pragma once
// Where a time falls among increasing layer times (forecast times, departures): the two
// layers around it and the weight of the later one, held at the first and last layers. The
// one rule by which flow fields, value functions and ensemble members interpolate in time.
#include <algorithm>
#include <cstddef>
#include <vector>

#include "core/clock.hpp"

namespace tideplan {

struct TimeBracket {
  std::size_t k0, k1;
  double w1;
};

inline TimeBracket bracket_time(const std::vector<UtcSeconds>& times, UtcSeconds t) {
  if (times.size() == 1 || t <= times.front()) return {0, 0, 0.0};
  if (t >= times.back()) return {times.size() - 1, times.size() - 1, 0.0};
  const std::size_t k1 = static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin());
  const std::size_t k0 = k1 - 1;
  return {k0, k1, (t - times[k0]) / (times[k1] - times[k0])};
}

}  // namespace tideplan
