#pragma once
// The scenario's operational area as the solver's grid: the CRS (area.crs, or the UTM zone of
// the area's centre), and a regular grid of area.resolution_m over the lon/lat box or the
// extent of area.polygon, snapped to multiples of the resolution.
#include <string>
#include <vector>

#include "core/grid/plane_grid.hpp"
#include "io/scenario/scenario.hpp"

namespace tideplan {

struct OperationalArea {
  std::string crs;  // as Projection takes it: "EPSG:32629" or WKT
  PlaneGrid grid;
  std::vector<std::uint8_t> outside;  // 1 = node outside area.polygon (empty without one)
};

// `model_extent` (lon_min, lon_max, lat_min, lat_max) is used when the scenario gives no
// area: the whole model then.
OperationalArea make_operational_area(const AreaSpec& area, const double model_extent[4]);

}  // namespace tideplan
