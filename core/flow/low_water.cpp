#include "core/flow/low_water.hpp"

#include <cmath>

namespace tideplan {

std::optional<LowWater> first_low_water(const std::vector<UtcSeconds>& t, const std::vector<float>& y,
                                        UtcSeconds after) {
  for (std::size_t k = 1; k + 1 < t.size(); ++k) {
    if (t[k + 1] < after) continue;
    const double y0 = y[k - 1], y1 = y[k], y2 = y[k + 1];
    if (!(std::isfinite(y0) && std::isfinite(y1) && std::isfinite(y2))) continue;
    if (!(y1 < y0 && y1 <= y2)) continue;
    const double a = t[k] - t[k - 1], b = t[k] - t[k + 1];  // a > 0 > b
    const double den = a * (y1 - y2) - b * (y1 - y0);
    double tv = t[k], yv = y1;
    if (den != 0) {
      tv = t[k] - 0.5 * (a * a * (y1 - y2) - b * b * (y1 - y0)) / den;
      // Level at the vertex from the Lagrange form of the parabola.
      const double x0 = t[k - 1], x1 = t[k], x2 = t[k + 1];
      yv = y0 * (tv - x1) * (tv - x2) / ((x0 - x1) * (x0 - x2)) + y1 * (tv - x0) * (tv - x2) / ((x1 - x0) * (x1 - x2)) +
           y2 * (tv - x0) * (tv - x1) / ((x2 - x0) * (x2 - x1));
    }
    if (tv < after) continue;
    return LowWater{tv, yv, k};
  }
  return std::nullopt;
}

}  // namespace tideplan
