#include "core/grid/curvilinear_grid.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace tideplan {

CurvilinearGrid::CurvilinearGrid(const ConformalGridSpec& spec) : spec_(spec) {
  if (!(spec.spacing_m > 0) || !(spec.width_m > spec.spacing_m) || !(spec.height_m > spec.spacing_m))
    throw std::invalid_argument("conformal grid: spacing and extents must be positive");
  m_full_ = m_ = static_cast<int>(std::lround(spec.width_m / spec.spacing_m));
  n_full_ = n_ = static_cast<int>(std::lround(spec.height_m / spec.spacing_m));
  half_diagonal_m_ = 0.5 * std::hypot(spec.width_m, spec.height_m);
}

std::complex<double> CurvilinearGrid::computational(double m, double n) const {
  const double d = spec_.spacing_m;
  return {(m + m_offset_ + 0.5) * d - 0.5 * m_full_ * d, (n + n_offset_ + 0.5) * d - 0.5 * n_full_ * d};
}

std::complex<double> CurvilinearGrid::map(std::complex<double> w) const {
  const std::complex<double> rot = std::polar(1.0, spec_.rotation_deg * std::numbers::pi / 180);
  return std::complex<double>(spec_.centre_x_m, spec_.centre_y_m) +
         rot * (w + spec_.bend * w * w / (2 * half_diagonal_m_));
}

std::complex<double> CurvilinearGrid::map_derivative(std::complex<double> w) const {
  const std::complex<double> rot = std::polar(1.0, spec_.rotation_deg * std::numbers::pi / 180);
  return rot * (1.0 + spec_.bend * w / half_diagonal_m_);
}

std::complex<double> CurvilinearGrid::point(double m, double n) const { return map(computational(m, n)); }

double CurvilinearGrid::xi_angle_rad(int m, int n) const { return std::arg(map_derivative(computational(m, n))); }

double CurvilinearGrid::u_face_length_m(int m, int n) const { return std::abs(point(m + 0.5, n + 0.5) - point(m + 0.5, n - 0.5)); }
double CurvilinearGrid::v_face_length_m(int m, int n) const { return std::abs(point(m + 0.5, n + 0.5) - point(m - 0.5, n + 0.5)); }
double CurvilinearGrid::u_centre_distance_m(int m, int n) const { return std::abs(point(m + 1, n) - point(m, n)); }
double CurvilinearGrid::v_centre_distance_m(int m, int n) const { return std::abs(point(m, n + 1) - point(m, n)); }

double CurvilinearGrid::cell_area_m2(int m, int n) const {
  const std::complex<double> a = point(m - 0.5, n - 0.5), b = point(m + 0.5, n - 0.5), c = point(m + 0.5, n + 0.5),
                             e = point(m - 0.5, n + 0.5);
  // Shoelace formula via the diagonals' cross product.
  const std::complex<double> p = c - a, q = e - b;
  return 0.5 * std::fabs(p.real() * q.imag() - p.imag() * q.real());
}

void CurvilinearGrid::crop(int m0, int m1, int n0, int n1) {
  if (m0 < 0 || n0 < 0 || m1 >= m_ || n1 >= n_ || m1 < m0 || n1 < n0)
    throw std::invalid_argument("conformal grid: crop outside the grid");
  m_offset_ += m0;
  n_offset_ += n0;
  m_ = m1 - m0 + 1;
  n_ = n1 - n0 + 1;
}

}  // namespace tideplan
