#pragma once
// An orthogonal curvilinear (boundary-fitted style) model grid in a projected plane, as
// hydrodynamic models such as Delft3D-FLOW use: centres (m, n), corners (m+1/2, n+1/2), and
// the metrics a finite-volume scheme needs. Index k = n * m_count + m (rows n along eta,
// columns m along xi), the C order of a Delft3D map file's [N][M] arrays.
#include <complex>
#include <cstddef>
#include <vector>

namespace tideplan {

// z = c + e^{i theta} (w + bend w^2 / (2 L)), w = xi + i eta measured from the rectangle's
// middle, L its half-diagonal. A complex-analytic map is conformal, so the grid stays
// orthogonal while its spacing |dz/dw| and orientation arg(dz/dw) vary smoothly.
struct ConformalGridSpec {
  double centre_x_m = 0, centre_y_m = 0;  // image of the rectangle's middle
  double width_m = 0, height_m = 0;       // computational rectangle (xi, eta extents)
  double spacing_m = 100;                 // computational cell size
  double rotation_deg = 0;
  std::complex<double> bend{0.1, 0.2};    // |bend| ~ relative spacing change at the edges
};

class CurvilinearGrid {
 public:
  explicit CurvilinearGrid(const ConformalGridSpec& spec);

  int m_count() const { return m_; }
  int n_count() const { return n_; }
  std::size_t size() const { return std::size_t(m_) * n_; }
  std::size_t index(int m, int n) const { return std::size_t(n) * m_ + m; }

  // Plane coordinates of the point at fractional computational indices (centre (m, n) is at
  // (m, n); corner (m+1/2, n+1/2) at (m + 0.5, n + 0.5)).
  std::complex<double> point(double m, double n) const;
  std::complex<double> centre(int m, int n) const { return point(m, n); }
  std::complex<double> corner(int m, int n) const { return point(m + 0.5, n + 0.5); }  // (m+1/2, n+1/2)
  // Angle (radians, counter-clockwise) from plane x to the xi direction at centre (m, n).
  double xi_angle_rad(int m, int n) const;

  // Finite-volume metrics. The u-face of (m, n) is shared with (m+1, n), the v-face with (m, n+1).
  double u_face_length_m(int m, int n) const;  // corners (m+1/2, n-1/2) .. (m+1/2, n+1/2)
  double v_face_length_m(int m, int n) const;
  double u_centre_distance_m(int m, int n) const;  // |centre(m+1,n) - centre(m,n)|
  double v_centre_distance_m(int m, int n) const;
  double cell_area_m2(int m, int n) const;  // quadrilateral of the four corners

  // Drops rows and columns outside [m0, m1] x [n0, n1] (inclusive).
  void crop(int m0, int m1, int n0, int n1);

 private:
  std::complex<double> map(std::complex<double> w) const;
  std::complex<double> map_derivative(std::complex<double> w) const;
  std::complex<double> computational(double m, double n) const;
  ConformalGridSpec spec_;
  int m_ = 0, n_ = 0, m_offset_ = 0, n_offset_ = 0, m_full_ = 0, n_full_ = 0;
  double half_diagonal_m_ = 1;
};

}  // namespace tideplan
