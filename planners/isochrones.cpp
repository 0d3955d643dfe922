#include "planners/isochrones.hpp"

#include <cmath>
#include <limits>

namespace tideplan {

Isochrones isochrones(const ValueSampler& value, const std::vector<UtcSeconds>& departures, double step_s) {
  Isochrones out;
  out.grid = value.value_function().grid;
  out.departures = departures;
  const std::size_t n = out.grid.size();
  out.value_s.assign(n * departures.size(), std::numeric_limits<float>::quiet_NaN());
  double largest = 0;
  for (std::size_t k = 0; k < departures.size(); ++k)
    for (std::size_t p = 0; p < n; ++p)
      if (const auto v = value.node_value(departures[k], p)) {
        out.value_s[k * n + p] = static_cast<float>(*v);
        largest = std::max(largest, *v);
      }
  for (int m = 0; m * step_s <= largest + 1e-9; ++m) out.levels_s.push_back(m * step_s);
  return out;
}

}  // namespace tideplan
