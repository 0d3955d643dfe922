#include <cmath>
#include <limits>

#include "core/solver/value_solver.hpp"

namespace tideplan {

double arrival_time_uniform(double dx, double dy, double wx, double wy, double r, double R) {
  // |d - w T| = r T + R squared: (|w|^2 - r^2) T^2 - 2 (d.w + r R) T + (|d|^2 - R^2) = 0.
  const double inf = std::numeric_limits<double>::infinity();
  const double c = dx * dx + dy * dy - R * R;
  if (c <= 0) return 0.0;
  const double a = wx * wx + wy * wy - r * r;
  const double b = -2.0 * (dx * wx + dy * wy + r * R);
  if (std::fabs(a) < 1e-12 * (r * r + 1e-300)) {
    return b < 0 ? -c / b : inf;
  }
  const double disc = b * b - 4 * a * c;
  if (disc < 0) return inf;
  // Stable roots of the quadratic.
  const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
  const double t1 = q / a, t2 = c / q;
  double best = inf;
  if (t1 > 0) best = t1;
  if (t2 > 0 && t2 < best) best = t2;
  return best;
}

}  // namespace tideplan
