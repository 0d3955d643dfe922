#pragma once
// A value function at a water point of a cell that the shoreline crosses. Renormalising the
// bilinear weights over the cell's water corners alone would move the point towards them,
// by up to half a cell along the shore, where V changes at full rate: an error of either
// sign that accumulates along paths that hug land. Instead V is the plane fitted by weighted
// least squares to the known nodes of the 4 x 4 nodes around the cell, exact for a linear V,
// and kept within the range of those values (extrapolating past them could only invent a
// shortcut). Used by the solver and by the planners' samplers alike.
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/grid/plane_grid.hpp"

namespace tideplan {

// (i0, j0): the cell's lower-left node; known(i, j, v) sets v and returns true where the node
// has a value. NaN when no node around has one.
template <class Known>
double shore_fit(const PlaneGrid& g, int i0, int j0, double x, double y, const Known& known) {
  double m[6] = {0, 0, 0, 0, 0, 0}, rhs[3] = {0, 0, 0};  // the normal equations, symmetric
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  int used = 0;
  for (int j = std::max(0, j0 - 1); j <= std::min(g.ny - 1, j0 + 2); ++j)
    for (int i = std::max(0, i0 - 1); i <= std::min(g.nx - 1, i0 + 2); ++i) {
      double v;
      if (!known(i, j, v)) continue;
      const double dx = (g.x(i) - x) / g.dx_m, dy = (g.y(j) - y) / g.dy_m;
      const double w = 1 / (dx * dx + dy * dy + 0.25);  // nearer nodes count more
      m[0] += w, m[1] += w * dx, m[2] += w * dy, m[3] += w * dx * dx, m[4] += w * dx * dy, m[5] += w * dy * dy;
      rhs[0] += w * v, rhs[1] += w * v * dx, rhs[2] += w * v * dy;
      lo = std::min(lo, v), hi = std::max(hi, v);
      ++used;
    }
  if (used == 0) return std::numeric_limits<double>::quiet_NaN();
  // The plane's value at (x, y) (the origin of dx, dy), by Cramer's rule; a weighted mean
  // where the known nodes are too few or in a line to fix a plane.
  const double a = m[0], b = m[1], c = m[2], d = m[3], e = m[4], f = m[5];
  const double det = a * (d * f - e * e) - b * (b * f - c * e) + c * (b * e - c * d);
  if (used < 3 || !(std::fabs(det) > 1e-9 * a * a * a)) return rhs[0] / a;
  const double value = (rhs[0] * (d * f - e * e) - b * (rhs[1] * f - e * rhs[2]) + c * (rhs[1] * e - d * rhs[2])) / det;
  return std::clamp(value, lo, hi);
}

}  // namespace tideplan
