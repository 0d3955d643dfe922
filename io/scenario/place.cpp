#include "io/scenario/place.hpp"

#include "core/errors.hpp"
#include "io/geo/projection.hpp"

namespace tideplan {

PlanePoint place_to_plane(const Place& place, const std::string& crs_wkt) {
  if (place.x_m && place.y_m) return {*place.x_m, *place.y_m};
  if (!place.geo) throw InputError("key '" + place.key + "': no position given");
  if (crs_wkt.empty())
    throw InputError("key '" + place.key +
                     "': lon/lat given but the flow artefact has no CRS (give x_m/y_m, or a crs variable)");
  const Projection proj(crs_wkt);
  PlanePoint p;
  proj.to_plane(place.geo->lon_deg, place.geo->lat_deg, p.x_m, p.y_m);
  return p;
}

}  // namespace tideplan
