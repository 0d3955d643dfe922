#include "core/flow/flow_refinement.hpp"

#include <cmath>

namespace tideplan {

FlowField refined_box(const FlowField& flow, int i0, int j0, int i1, int j1, int factor) {
  const PlaneGrid& g = flow.grid;
  FlowField fine;
  fine.grid.nx = (i1 - i0) * factor + 1;
  fine.grid.ny = (j1 - j0) * factor + 1;
  fine.grid.x0_m = g.x(i0);
  fine.grid.y0_m = g.y(j0);
  fine.grid.dx_m = g.dx_m / factor;
  fine.grid.dy_m = g.dy_m / factor;
  fine.times = flow.times;
  fine.crs_wkt = flow.crs_wkt;
  const std::size_t n = g.size(), m = fine.grid.size(), layers = flow.times.size();
  const bool clearance = !flow.clearance_m.empty();
  fine.u_mps.resize(layers * m);
  fine.v_mps.resize(layers * m);
  fine.obstacle.resize(layers * m);
  if (clearance) fine.clearance_m.resize(layers * m);
  for (std::size_t k = 0; k < layers; ++k)
    for (int j = 0; j < fine.grid.ny; ++j)
      for (int i = 0; i < fine.grid.nx; ++i) {
        // The coarse cell and the weights within it; a node on the box's last row or column
        // lies on the cell's far edge.
        const int ci = std::min(i0 + i / factor, i1 - 1), cj = std::min(j0 + j / factor, j1 - 1);
        const double a = double(i - (ci - i0) * factor) / factor, b = double(j - (cj - j0) * factor) / factor;
        const std::size_t p = k * n + g.index(ci, cj), q = k * m + fine.grid.index(i, j);
        auto lerp = [&](const std::vector<float>& f) {
          return static_cast<float>((1 - a) * (1 - b) * f[p] + a * (1 - b) * f[p + 1] + (1 - a) * b * f[p + g.nx] +
                                    a * b * f[p + g.nx + 1]);
        };
        fine.u_mps[q] = lerp(flow.u_mps);
        fine.v_mps[q] = lerp(flow.v_mps);
        if (clearance) {
          fine.clearance_m[q] = lerp(flow.clearance_m);
        } else {  // flags only: the nearest coarse node's
          const int ni = static_cast<int>(std::lround(ci + a)), nj = static_cast<int>(std::lround(cj + b));
          fine.obstacle[q] = flow.obstacle[k * n + g.index(ni, nj)];
        }
      }
  fine.flags_from_clearance();
  return fine;
}

}  // namespace tideplan
