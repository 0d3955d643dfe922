#pragma once
// The depths below the surface at which a vehicle may travel, and what changing between them
// costs: in an estuary the current changes with depth (the ebb runs fastest near the surface,
// a stratified estuary's bottom water may flow up-estuary), so the depth is a decision as the
// heading is. The vehicle holds one of the depths; changing from one to another takes the
// height difference over the vertical speed, during which it drifts with the current
// (docs/solver.md, "Travel depth").
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace tideplan {

struct TravelDepths {
  std::vector<double> depths_m;  // below the surface, ascending
  // Of a climb or dive through the water; +inf: changing depth takes no time.
  double vertical_speed_mps = std::numeric_limits<double>::infinity();

  std::size_t count() const { return depths_m.size(); }
  // Seconds to change from depth a to depth b (indices).
  double change_time_s(std::size_t a, std::size_t b) const {
    return std::isinf(vertical_speed_mps) ? 0.0 : std::fabs(depths_m[a] - depths_m[b]) / vertical_speed_mps;
  }
  // Seconds to dive from the surface, where the vehicle is launched, to depth a.
  double descent_time_s(std::size_t a) const {
    return std::isinf(vertical_speed_mps) ? 0.0 : depths_m[a] / vertical_speed_mps;
  }
  // InputError naming what is wrong (`what`: the key the values came from).
  void check(const std::string& what = "travel depths") const;
};

}  // namespace tideplan
