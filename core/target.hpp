#pragma once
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
};

}  // namespace tideplan
