#pragma once
// A regular Cartesian grid of nodes in a projected CRS (metres). Nodes are cell centres;
// index (i, j) is column i along x (east) and row j along y (north, increasing).
#include <cmath>
#include <cstddef>

namespace tideplan {

// A point of the plane, in the grid's projected CRS.
struct PlanePoint {
  double x_m = 0, y_m = 0;
};

struct PlaneGrid {
  int nx = 0, ny = 0;
  double x0_m = 0, y0_m = 0;  // coordinates of node (0, 0)
  double dx_m = 1, dy_m = 1;

  std::size_t size() const { return static_cast<std::size_t>(nx) * ny; }
  std::size_t index(int i, int j) const { return static_cast<std::size_t>(j) * nx + i; }
  double x(int i) const { return x0_m + i * dx_m; }
  double y(int j) const { return y0_m + j * dy_m; }
  double x_max_m() const { return x(nx - 1); }
  double y_max_m() const { return y(ny - 1); }
  // Continuous node coordinates of a point: node i sits at fi == i.
  double fi(double x_m) const { return (x_m - x0_m) / dx_m; }
  double fj(double y_m) const { return (y_m - y0_m) / dy_m; }
  bool contains(double x_m, double y_m) const {
    const double a = fi(x_m), b = fj(y_m);
    return a >= 0 && b >= 0 && a <= nx - 1 && b <= ny - 1;
  }
  bool same_as(const PlaneGrid& o) const {
    auto close = [](double a, double b, double s) { return std::fabs(a - b) <= 1e-6 * s; };
    return nx == o.nx && ny == o.ny && close(x0_m, o.x0_m, dx_m) && close(y0_m, o.y0_m, dy_m) &&
           close(dx_m, o.dx_m, dx_m) && close(dy_m, o.dy_m, dy_m);
  }
};

}  // namespace tideplan
