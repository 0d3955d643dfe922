#pragma once
// The scenario's operational area as the solver's grid: the CRS (area.crs, or the UTM zone of
// the area's centre), and a regular grid of area.resolution_m over the lon/lat box or the
// extent of area.polygon, snapped to multiples of the resolution.
#include <string>
#include <vector>

#include "core/grid/plane_grid.hpp"
#include "io/readers/model_forecast.hpp"
#include "io/scenario/scenario.hpp"

namespace tideplan {

struct OperationalArea {
  std::string crs;  // as Projection takes it: "EPSG:32629" or WKT
  PlaneGrid grid;
  std::vector<std::uint8_t> outside;  // 1 = node outside area.polygon (empty without one)
};

// `model_extent` (lon_min, lon_max, lat_min, lat_max) is used when the scenario gives no
// area: the whole model then. InputError (area.resolution_m) when a side would have more
// than kMaxNodesPerSide nodes.
OperationalArea make_operational_area(const AreaSpec& area, const double model_extent[4]);

inline constexpr int kMaxNodesPerSide = 1 << 30;

// The node counts of the grid make_operational_area lays out, as doubles (a resolution far
// too fine gives counts no int holds), found without allocating anything: for the memory
// check a stage makes before it allocates per-node buffers.
struct OperationalGridSize {
  double nx = 0, ny = 0;
  double nodes() const { return nx * ny; }
};
OperationalGridSize operational_grid_size(const AreaSpec& area, const double model_extent[4]);

// The lon/lat extent of the model's active cells (lon_min, lon_max, lat_min, lat_max), the
// `model_extent` above; InputError when the model has none.
void model_geographic_extent(const ModelGrid& grid, double extent[4]);

}  // namespace tideplan
