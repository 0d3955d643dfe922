#pragma once
// Places of a scenario (target, tide station, rendezvous starts) in the projected CRS.
#include <string>

#include "core/grid/plane_grid.hpp"
#include "io/scenario/scenario.hpp"

namespace tideplan {

// lon/lat places are projected with the artefact's CRS; x_m/y_m places are taken as given.
// InputError when a lon/lat place meets an artefact without a CRS.
PlanePoint place_to_plane(const Place& place, const std::string& crs_wkt);

}  // namespace tideplan
