#pragma once
// Isochrones: V(t, .) at chosen departure times with the contour levels 0, step, 2 step, ...
// The contouring itself is GDAL's (the export stage), so this is the raster and its levels.
#include <vector>

#include "core/products/isochrone_maps.hpp"
#include "planners/value_sampler.hpp"

namespace tideplan {

// Departures must lie within the value function's departure span (the caller checks).
Isochrones isochrones(const ValueSampler& value, const std::vector<UtcSeconds>& departures, double step_s);

}  // namespace tideplan
