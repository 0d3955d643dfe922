#include "io/stages/travel_depth_stages.hpp"

#include <algorithm>
#include <cstdio>

namespace tideplan {

std::string travel_depth_label(double depth_m) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%gm", depth_m);
  return buf;
}

std::filesystem::path travel_depth_artefact(const Scenario& s, std::size_t k, const std::string& file) {
  return s.work_dir / ("depth-" + travel_depth_label(s.vehicle.depth->travel.depths_m[k])) / file;
}

Scenario scenario_at_travel_depth(const Scenario& s, std::size_t k) {
  Scenario at = s;
  const DepthSpec& d = *s.vehicle.depth;
  at.forecast.current_layer = travel_depth_label(d.travel.depths_m[k]);
  at.vehicle.min_depth_m = std::max(s.vehicle.min_depth_m, d.min_water_m(k));
  return at;
}

}  // namespace tideplan
