#pragma once
// |(x, y)| of a vector in the plane (metres, m/s): a square root, not std::hypot, whose care for
// overflow buys nothing at an estuary's scale and made it 15 % of a gain map. The one helper
// for the solver's step, the paths and the target disc.
#include <cmath>

namespace tideplan {

inline double length(double x, double y) { return std::sqrt(x * x + y * y); }

}  // namespace tideplan
