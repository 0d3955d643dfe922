#pragma once
// Shore points: where the shoreline (the zero of the water clearance) crosses the grid's
// edges. The value function has a boundary layer at the shore - a vehicle right at the water's
// edge meets a weaker current than one half a cell out - that no extension of the node values
// captures: a plane fitted to the water nodes and extrapolated to the edge credited every step
// along a bank with the difference between the first and second rows of nodes, and paths that
// hug land came out up to 12 % faster than the vehicle can go (docs/solver.md). So the solver
// gives each crossing its own value, updated by the same dynamic-programming step as a node,
// and a foot point in a cell that the shoreline cuts is interpolated linearly over the cell's
// water polygon (water corners and crossings): a convex combination of known values, exact for
// a linear V, which neither extrapolates nor takes values from across land.
//
// Edges are numbered horizontal first, (i, j) -> (i + 1, j) at j (nx - 1) + i, then vertical,
// (i, j) -> (i, j + 1) at (nx - 1) ny + j nx + i.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "core/grid/plane_grid.hpp"

namespace tideplan {

inline std::size_t edge_count(const PlaneGrid& g) {
  return static_cast<std::size_t>(g.nx - 1) * g.ny + static_cast<std::size_t>(g.nx) * (g.ny - 1);
}
inline std::size_t horizontal_edge(const PlaneGrid& g, int i, int j) {
  return static_cast<std::size_t>(j) * (g.nx - 1) + i;
}
inline std::size_t vertical_edge(const PlaneGrid& g, int i, int j) {
  return static_cast<std::size_t>(g.nx - 1) * g.ny + static_cast<std::size_t>(j) * g.nx + i;
}

// The two nodes of edge e.
inline void edge_nodes(const PlaneGrid& g, std::size_t e, std::size_t& a, std::size_t& b) {
  const std::size_t horizontal = static_cast<std::size_t>(g.nx - 1) * g.ny;
  if (e < horizontal) {
    const int j = static_cast<int>(e / (g.nx - 1)), i = static_cast<int>(e % (g.nx - 1));
    a = g.index(i, j), b = a + 1;
  } else {
    const std::size_t v = e - horizontal;
    a = v, b = v + g.nx;
  }
}

// Where the clearance, linear along edge e, is zero: the fraction from its first node; false
// when the edge does not cross the shoreline (both ends in water or both in an obstacle).
// `clearance`: node clearances, indexed by node (an array, or a view computing them).
template <class Clearance>
bool edge_crossing(const PlaneGrid& g, const Clearance& clearance, std::size_t e, double& x, double& y) {
  std::size_t a, b;
  edge_nodes(g, e, a, b);
  const double ca = clearance[a], cb = clearance[b];
  if ((ca > 0) == (cb > 0)) return false;
  const double f = ca / (ca - cb);
  const double xa = g.x(static_cast<int>(a % g.nx)), ya = g.y(static_cast<int>(a / g.nx));
  const double xb = g.x(static_cast<int>(b % g.nx)), yb = g.y(static_cast<int>(b / g.nx));
  x = xa + f * (xb - xa), y = ya + f * (yb - ya);
  return true;
}

// The water end of a crossing edge.
inline std::size_t water_end(const PlaneGrid& g, const float* clearance, std::size_t e) {
  std::size_t a, b;
  edge_nodes(g, e, a, b);
  return clearance[a] > 0 ? a : b;
}

// The value at (x, y) linear over a fan of triangles on the convex polygon (vx, vy) with values
// vv (m vertices, in order round it); a point outside the polygon takes the nearest triangle's
// weights, clamped to be non-negative, so the result is always a convex combination of vv.
// `area`: a cell's area, the scale below which a triangle counts as degenerate. NaN when m = 0.
inline double polygon_value(const double* vx, const double* vy, const double* vv, int m, double x, double y,
                            double area) {
  if (m == 0) return std::numeric_limits<double>::quiet_NaN();
  if (m == 1) return vv[0];
  if (m == 2) {
    const double dx = vx[1] - vx[0], dy = vy[1] - vy[0], len2 = dx * dx + dy * dy;
    const double f = len2 > 0 ? std::clamp(((x - vx[0]) * dx + (y - vy[0]) * dy) / len2, 0.0, 1.0) : 0.0;
    return (1 - f) * vv[0] + f * vv[1];
  }
  double best_min = -std::numeric_limits<double>::infinity(), best = vv[0];
  for (int k = 1; k + 1 < m; ++k) {
    // Barycentric coordinates of (x, y) in triangle (0, k, k + 1).
    const double x1 = vx[k] - vx[0], y1 = vy[k] - vy[0], x2 = vx[k + 1] - vx[0], y2 = vy[k + 1] - vy[0];
    const double det = x1 * y2 - x2 * y1;
    if (!(std::fabs(det) > 1e-9 * area)) continue;  // crossing on a corner: degenerate
    const double px = x - vx[0], py = y - vy[0];
    const double b1 = (px * y2 - x2 * py) / det, b2 = (x1 * py - px * y1) / det, b0 = 1 - b1 - b2;
    const double lowest = std::min(b0, std::min(b1, b2));
    if (lowest <= best_min) continue;
    best_min = lowest;
    const double w0 = std::max(b0, 0.0), w1 = std::max(b1, 0.0), w2 = std::max(b2, 0.0), sum = w0 + w1 + w2;
    best = (w0 * vv[0] + w1 * vv[k] + w2 * vv[k + 1]) / sum;
    if (lowest >= 0) break;
  }
  return best;
}

// V at the water point (x, y) of the cell with lower-left node (i0, j0): linear over a fan of
// triangles on the cell's water polygon, corners in water with a value (node(p, v)) and the
// shoreline's crossings of the cell's edges with one (edge(e, v)), in order round the cell.
// A point of the curved water region outside the polygon takes the nearest triangle's
// weights, clamped to be non-negative. NaN when no vertex has a value.
template <class Clearance, class NodeValue, class EdgeValue>
double cut_cell_value(const PlaneGrid& g, const Clearance& clearance, int i0, int j0, double x, double y,
                      const NodeValue& node, const EdgeValue& edge) {
  double vx[8], vy[8], vv[8];
  int m = 0;
  const int ci[4] = {i0, i0 + 1, i0 + 1, i0}, cj[4] = {j0, j0, j0 + 1, j0 + 1};
  // The edge leaving corner k (counter-clockwise): bottom, right, top, left.
  const std::size_t edges[4] = {horizontal_edge(g, i0, j0), vertical_edge(g, i0 + 1, j0), horizontal_edge(g, i0, j0 + 1),
                                vertical_edge(g, i0, j0)};
  for (int k = 0; k < 4; ++k) {
    const std::size_t p = g.index(ci[k], cj[k]);
    double v;
    if (clearance[p] > 0 && node(p, v)) vx[m] = g.x(ci[k]), vy[m] = g.y(cj[k]), vv[m++] = v;
    double ex, ey;
    if (edge_crossing(g, clearance, edges[k], ex, ey) && edge(edges[k], v)) vx[m] = ex, vy[m] = ey, vv[m++] = v;
  }
  return polygon_value(vx, vy, vv, m, x, y, g.dx_m * g.dy_m);
}

}  // namespace tideplan
