#include "core/grid/curvilinear_interpolation.hpp"

#include <algorithm>
#include <cmath>

namespace tideplan {

bool inverse_bilinear(const double a[2], const double b[2], const double c[2], const double d[2], double px,
                      double py, double& s, double& t) {
  const double e0 = a[0] - b[0] + c[0] - d[0], e1 = a[1] - b[1] + c[1] - d[1];
  s = t = 0.5;
  for (int it = 0; it < 30; ++it) {
    const double fx = a[0] + s * (b[0] - a[0]) + t * (d[0] - a[0]) + s * t * e0 - px;
    const double fy = a[1] + s * (b[1] - a[1]) + t * (d[1] - a[1]) + s * t * e1 - py;
    const double j00 = b[0] - a[0] + t * e0, j01 = d[0] - a[0] + s * e0;
    const double j10 = b[1] - a[1] + t * e1, j11 = d[1] - a[1] + s * e1;
    const double det = j00 * j11 - j01 * j10;
    if (!(std::fabs(det) > 1e-12)) return false;
    const double ds = (fx * j11 - fy * j01) / det, dt = (fy * j00 - fx * j10) / det;
    s -= ds;
    t -= dt;
    if (std::fabs(ds) + std::fabs(dt) < 1e-12) break;
  }
  const double eps = 1e-9;
  return s >= -eps && s <= 1 + eps && t >= -eps && t <= 1 + eps;
}

CurvilinearInterpolation build_curvilinear_interpolation(int rows, int cols, const std::vector<double>& x,
                                                         const std::vector<double>& y, const PlaneGrid& g) {
  CurvilinearInterpolation out;
  out.inside.assign(g.size(), 0);
  out.nearest.assign(g.size(), -1);
  std::vector<Eigen::Triplet<float>> entries;
  entries.reserve(4 * g.size());
  std::vector<std::uint8_t> done(g.size(), 0);
  for (int r = 0; r + 1 < rows; ++r)
    for (int c = 0; c + 1 < cols; ++c) {
      const std::size_t ia = std::size_t(r) * cols + c, ib = ia + 1, ic = ia + cols + 1, id = ia + cols;
      const double A[2] = {x[ia], y[ia]}, B[2] = {x[ib], y[ib]}, C[2] = {x[ic], y[ic]}, D[2] = {x[id], y[id]};
      if (!(std::isfinite(A[0] + A[1] + B[0] + B[1] + C[0] + C[1] + D[0] + D[1]))) continue;
      const double xmin = std::min({A[0], B[0], C[0], D[0]}), xmax = std::max({A[0], B[0], C[0], D[0]});
      const double ymin = std::min({A[1], B[1], C[1], D[1]}), ymax = std::max({A[1], B[1], C[1], D[1]});
      const int i0 = std::max(0, static_cast<int>(std::ceil(g.fi(xmin) - 1e-9)));
      const int i1 = std::min(g.nx - 1, static_cast<int>(std::floor(g.fi(xmax) + 1e-9)));
      const int j0 = std::max(0, static_cast<int>(std::ceil(g.fj(ymin) - 1e-9)));
      const int j1 = std::min(g.ny - 1, static_cast<int>(std::floor(g.fj(ymax) + 1e-9)));
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) {
          const std::size_t node = g.index(i, j);
          if (done[node]) continue;  // on an edge shared by two quadrilaterals: the first
          double s, t;
          if (!inverse_bilinear(A, B, C, D, g.x(i), g.y(j), s, t)) continue;
          s = std::clamp(s, 0.0, 1.0);
          t = std::clamp(t, 0.0, 1.0);
          const int row = static_cast<int>(node);
          const std::size_t corner[4] = {ia, ib, ic, id};
          const double w[4] = {(1 - s) * (1 - t), s * (1 - t), s * t, (1 - s) * t};
          int best = 0;
          for (int k = 0; k < 4; ++k) {
            entries.emplace_back(row, int(corner[k]), float(w[k]));
            if (w[k] > w[best]) best = k;
          }
          out.nearest[node] = static_cast<int>(corner[best]);
          done[node] = out.inside[node] = 1;
        }
    }
  out.weights.resize(static_cast<Eigen::Index>(g.size()), static_cast<Eigen::Index>(std::size_t(rows) * cols));
  out.weights.setFromTriplets(entries.begin(), entries.end());
  return out;
}

}  // namespace tideplan
