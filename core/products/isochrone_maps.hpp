#pragma once
// Isochrone rasters as products: V(t, .) at chosen departure times and the contour levels
// (planners/isochrones.hpp computes them, the export contours them with GDAL).
#include <vector>

#include "core/clock.hpp"
#include "core/grid/plane_grid.hpp"

namespace tideplan {

struct Isochrones {
  PlaneGrid grid;
  std::vector<UtcSeconds> departures;
  std::vector<float> value_s;   // [departure][y][x], NaN where unreachable
  std::vector<double> levels_s;  // 0, step, ... up to the largest reachable value
};

}  // namespace tideplan
