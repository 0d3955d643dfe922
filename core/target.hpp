#pragma once
#include <cmath>

namespace tideplan {

// The target disc in projected coordinates (metres).
struct TargetDisc {
  double x_m = 0, y_m = 0, radius_m = 0;
  // Square roots and squares, not std::hypot: its care for overflow, needless at the scale of
  // an estuary, made it 4 % of a gain map (every path step asks `contains`).
  double distance_to_centre(double x, double y) const {
    return std::sqrt((x - x_m) * (x - x_m) + (y - y_m) * (y - y_m));
  }
  bool contains(double x, double y) const {
    return (x - x_m) * (x - x_m) + (y - y_m) * (y - y_m) <= radius_m * radius_m;
  }
};

}  // namespace tideplan
