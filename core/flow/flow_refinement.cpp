#include "core/flow/flow_refinement.hpp"

#include <cmath>
#include <vector>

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
  // Each fine node's coarse cell and weights, the same at every time; a node on the box's last
  // row or column lies on the cell's far edge.
  struct Weights {
    std::size_t p;  // the cell's lower-left coarse node
    double a, b;
    std::size_t nearest;  // the coarse node nearest (flags only)
  };
  std::vector<Weights> at(m);
  for (int j = 0; j < fine.grid.ny; ++j)
    for (int i = 0; i < fine.grid.nx; ++i) {
      const int ci = std::min(i0 + i / factor, i1 - 1), cj = std::min(j0 + j / factor, j1 - 1);
      const double a = double(i - (ci - i0) * factor) / factor, b = double(j - (cj - j0) * factor) / factor;
      const int ni = static_cast<int>(std::lround(ci + a)), nj = static_cast<int>(std::lround(cj + b));
      at[fine.grid.index(i, j)] = {g.index(ci, cj), a, b, g.index(ni, nj)};
    }
  for (std::size_t k = 0; k < layers; ++k)
    for (std::size_t q = 0; q < m; ++q) {
      const Weights& w = at[q];
      const std::size_t p = k * n + w.p;
      auto lerp = [&](const std::vector<float>& f) {
        return static_cast<float>((1 - w.a) * (1 - w.b) * f[p] + w.a * (1 - w.b) * f[p + 1] +
                                  (1 - w.a) * w.b * f[p + g.nx] + w.a * w.b * f[p + g.nx + 1]);
      };
      fine.u_mps[k * m + q] = lerp(flow.u_mps);
      fine.v_mps[k * m + q] = lerp(flow.v_mps);
      if (clearance) fine.clearance_m[k * m + q] = lerp(flow.clearance_m);
      else fine.obstacle[k * m + q] = flow.obstacle[k * n + w.nearest];
    }
  fine.flags_from_clearance();
  return fine;
}

}  // namespace tideplan
