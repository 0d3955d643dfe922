#pragma once
#include <algorithm>
#include <cmath>

#include "core/plane_length.hpp"

namespace tideplan {

// The target disc in projected coordinates (metres).
struct TargetDisc {
  double x_m = 0, y_m = 0, radius_m = 0;
  double distance_to_centre(double x, double y) const { return length(x - x_m, y - y_m); }
  // Squares, no square root: every path step asks it.
  bool contains(double x, double y) const {
    return (x - x_m) * (x - x_m) + (y - y_m) * (y - y_m) <= radius_m * radius_m;
  }
  // Whether a straight move from (x, y) by (sx, sy) comes into the disc anywhere along it (a
  // long step may cross it and end outside).
  bool meets(double x, double y, double sx, double sy) const {
    const double a = sx * sx + sy * sy;
    const double f = a > 0 ? std::clamp(-(sx * (x - x_m) + sy * (y - y_m)) / a, 0.0, 1.0) : 0.0;
    return contains(x + f * sx, y + f * sy);
  }
  // Of a straight move from (x, y) by (sx, sy) that comes into the disc, the fraction of it
  // flown when it crosses the circle (0 when it starts inside).
  double entry_fraction(double x, double y, double sx, double sy) const {
    const double dx = x - x_m, dy = y - y_m;
    const double a = sx * sx + sy * sy, b = sx * dx + sy * dy, c = dx * dx + dy * dy - radius_m * radius_m;
    if (!(a > 0)) return 0;
    const double root = std::sqrt(std::max(0.0, b * b - a * c));
    return std::clamp((-b - root) / a, 0.0, 1.0);
  }
};

}  // namespace tideplan
