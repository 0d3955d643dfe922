#include "io/scenario/depth_spec.hpp"

namespace tideplan {

void read_depth(const ScenarioFile& f, Scenario& s) {
  DepthSpec d;
  // Read whether or not they are used, so that a typo fails before a depth plan is asked for.
  d.travel.vertical_speed_mps = f.positive_at_most("vehicle.vertical_speed_mps", 10, "m/s");
  d.bottom_clearance_m = f.non_negative("vehicle.bottom_clearance_m");
  if (d.bottom_clearance_m > 100) f.fail("vehicle.bottom_clearance_m", "a clearance of at most 100 m");
  const std::size_t n = f.list_size("vehicle.depths_m");
  if (n > 8) f.fail("vehicle.depths_m", "at most 8 travel depths (each is a solve)");
  for (std::size_t k = 0; k < n; ++k) {
    const std::string key = "vehicle.depths_m[" + std::to_string(k) + "]";
    const double z = f.non_negative(key);
    if (z > 500) f.fail(key, "a travel depth of at most 500 m below the surface");
    if (k > 0 && !(z > d.travel.depths_m.back())) f.fail(key, "depths in ascending order, each once");
    d.travel.depths_m.push_back(z);
  }
  if (n == 1) f.fail("vehicle.depths_m", "two or more travel depths (one depth: forecast.current_layer: 5m)");
  if (n >= 2) s.vehicle.depth = d;
}

}  // namespace tideplan
