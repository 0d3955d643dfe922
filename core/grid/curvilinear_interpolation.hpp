#pragma once
// Bilinear interpolation from the cell centres of a curvilinear model grid to the nodes of a
// PlaneGrid: each node is located in the quadrilateral of four neighbouring centres, its
// bilinear coordinates found once, and the weights kept as a sparse matrix (nodes x model
// cells) that is then applied to every field and every time step.
#include <Eigen/SparseCore>

#include <cstdint>
#include <vector>

#include "core/grid/plane_grid.hpp"

namespace tideplan {

struct CurvilinearInterpolation {
  Eigen::SparseMatrix<float, Eigen::RowMajor> weights;  // row: node, column: model cell
  std::vector<std::uint8_t> inside;                      // node lies within the model grid
  std::vector<int> nearest;  // the model cell of largest weight (-1 outside): whose wet flag the node takes
};

// `x`, `y`: projected positions of the model's cell centres, row-major rows x cols; NaN marks
// a centre the model does not place (its quadrilaterals are left out).
CurvilinearInterpolation build_curvilinear_interpolation(int rows, int cols, const std::vector<double>& x,
                                                         const std::vector<double>& y, const PlaneGrid& target);

// Bilinear coordinates (s, t) of point p in the quadrilateral a, b, c, d (counter-clockwise
// or clockwise, a-b along s, a-d along t), by Newton's method; false when p lies outside or
// the quadrilateral is degenerate.
bool inverse_bilinear(const double a[2], const double b[2], const double c[2], const double d[2], double px,
                      double py, double& s, double& t);

}  // namespace tideplan
