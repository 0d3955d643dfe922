#pragma once
// Isochrones: V(t, .) at chosen departure times with the contour levels 0, step, 2 step, ...
// The contouring itself is GDAL's (the export stage), so this is the raster and its levels.
#include <vector>

#include "planners/value_sampler.hpp"

namespace tideplan {

struct Isochrones {
  PlaneGrid grid;
  std::vector<UtcSeconds> departures;
  std::vector<float> value_s;   // [departure][y][x], NaN where unreachable
  std::vector<double> levels_s;  // 0, step, ... up to the largest reachable value
};

// Departures must lie within the value function's departure span (the caller checks).
Isochrones isochrones(const ValueSampler& value, const std::vector<UtcSeconds>& departures, double step_s);

}  // namespace tideplan
