#include "core/flow/water_clearance.hpp"

#include <algorithm>
#include <cmath>

namespace tideplan {

void clearance_from_level(const PlaneGrid& g, const float* level, int max_cells, std::vector<float>& out) {
  const std::size_t n = g.size();
  const float far = static_cast<float>(max_cells * std::min(g.dx_m, g.dy_m));
  std::vector<float> nearest(n, far);
  auto water = [&](std::size_t p) { return !(level[p] <= 0); };  // NaN: no information, not an obstacle
  // Every point where the boundary crosses an edge lowers the distance of the nodes around.
  auto crossing = [&](int i, int j, int di, int dj) {
    const std::size_t p = g.index(i, j), q = g.index(i + di, j + dj);
    if (std::isnan(level[p]) || std::isnan(level[q]) || water(p) == water(q)) return;
    const double f = level[p] / (double(level[p]) - level[q]);  // 0 at p, 1 at q
    const double cx = g.x(i) + f * di * g.dx_m, cy = g.y(j) + f * dj * g.dy_m;
    for (int b = std::max(0, j - max_cells); b <= std::min(g.ny - 1, j + max_cells); ++b)
      for (int a = std::max(0, i - max_cells); a <= std::min(g.nx - 1, i + max_cells); ++a) {
        float& d = nearest[g.index(a, b)];
        d = std::min(d, static_cast<float>(std::hypot(g.x(a) - cx, g.y(b) - cy)));
      }
  };
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      if (i + 1 < g.nx) crossing(i, j, 1, 0);
      if (j + 1 < g.ny) crossing(i, j, 0, 1);
    }
  out.resize(n);
  for (std::size_t p = 0; p < n; ++p) out[p] = water(p) ? nearest[p] : -nearest[p];
}

void clearance_from_flags(const PlaneGrid& g, const std::uint8_t* obstacle, int max_cells, std::vector<float>& out) {
  std::vector<float> level(g.size());
  for (std::size_t p = 0; p < level.size(); ++p) level[p] = obstacle[p] ? -1.0f : 1.0f;
  clearance_from_level(g, level.data(), max_cells, out);
}

}  // namespace tideplan
