#include "io/stages/target_in_water.hpp"

#include <cmath>

#include "core/errors.hpp"
#include "io/scenario/place.hpp"

namespace tideplan {

TargetDisc disc_in_water(const Scenario& s, const FlowField& flow, const Place& centre, double radius_m,
                         const std::string& key) {
  const PlanePoint c = place_to_plane(centre, flow.crs_wkt);
  const PlaneGrid& g = flow.grid;
  auto m = [](double v) { return std::to_string(std::lround(v)); };
  if (!g.contains(c.x_m, c.y_m))
    throw InputError(s.file.string() + ": key '" + key + "': the centre (" + m(c.x_m) + ", " + m(c.y_m) +
                     ") m lies outside the grid of the operational area (x " + m(g.x0_m) + " to " + m(g.x_max_m()) +
                     ", y " + m(g.y0_m) + " to " + m(g.y_max_m()) + ")");
  const int i = static_cast<int>(std::lround(g.fi(c.x_m)));
  const int j = static_cast<int>(std::lround(g.fj(c.y_m)));
  for (std::size_t k = 0; k < flow.times.size(); ++k)
    if (flow.obstacle[flow.at(k, i, j)])
      throw InputError(s.file.string() + ": key '" + key + "': the centre lies on an obstacle (land, a drying flat or an "
                       "exclusion zone) at " + format_iso8601(flow.times[k]) + " (expected a place in water)");
  return {c.x_m, c.y_m, radius_m};
}

TargetDisc target_in_water(const Scenario& s, const FlowField& flow) {
  return disc_in_water(s, flow, s.target.centre, s.target.radius_m, "target");
}

}  // namespace tideplan
