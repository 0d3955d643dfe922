#pragma once
#include <cmath>

namespace tideplan {

// The target disc in projected coordinates (metres).
struct TargetDisc {
  double x_m = 0, y_m = 0, radius_m = 0;
  double distance_to_centre(double x, double y) const { return std::hypot(x - x_m, y - y_m); }
  bool contains(double x, double y) const { return distance_to_centre(x, y) <= radius_m; }
};

}  // namespace tideplan
