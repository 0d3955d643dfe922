#pragma once
// Low water in a sampled water-level series.
#include <optional>
#include <vector>

#include "core/clock.hpp"

namespace tideplan {

struct LowWater {
  UtcSeconds time = 0;
  double level_m = 0;
  std::size_t sample = 0;  // the lowest sample
};

// The first low water at or after `after`: the first sample lower than the one before it and
// not higher than the one after it, refined to the vertex of the parabola through the three
// (samples every 10 min would otherwise put the window start up to 5 min off). NaN samples
// break the series. nullopt when the series has no such minimum after `after`.
std::optional<LowWater> first_low_water(const std::vector<UtcSeconds>& times, const std::vector<float>& level_m,
                                        UtcSeconds after);

}  // namespace tideplan
