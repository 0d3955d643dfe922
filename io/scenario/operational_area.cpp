#include "io/scenario/operational_area.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"
#include "io/geo/polygon_raster.hpp"
#include "io/geo/projection.hpp"

namespace tideplan {

OperationalArea make_operational_area(const AreaSpec& area, const double model_extent[4]) {
  double box[4] = {area.lon_min, area.lon_max, area.lat_min, area.lat_max};
  const bool has_box = area.lon_max > area.lon_min && area.lat_max > area.lat_min;
  if (!area.polygon.empty()) geographic_extent(area.polygon, "area.polygon", box);
  else if (!has_box) std::copy(model_extent, model_extent + 4, box);
  OperationalArea out;
  out.crs = area.crs == "auto" ? Projection::utm_zone_for(0.5 * (box[0] + box[1]), 0.5 * (box[2] + box[3])) : area.crs;
  const Projection proj(out.crs);
  // The box's edges are curves in the plane: sample them densely for the extent.
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  const int samples = 64;
  for (int k = 0; k <= samples; ++k) {
    const double f = double(k) / samples;
    const double pts[4][2] = {{box[0] + f * (box[1] - box[0]), box[2]},
                              {box[0] + f * (box[1] - box[0]), box[3]},
                              {box[0], box[2] + f * (box[3] - box[2])},
                              {box[1], box[2] + f * (box[3] - box[2])}};
    for (const auto& p : pts) {
      double x, y;
      proj.to_plane(p[0], p[1], x, y);
      xmin = std::min(xmin, x), xmax = std::max(xmax, x), ymin = std::min(ymin, y), ymax = std::max(ymax, y);
    }
  }
  const double h = area.resolution_m;
  const double xa = std::floor(xmin / h) * h, xb = std::ceil(xmax / h) * h;
  const double ya = std::floor(ymin / h) * h, yb = std::ceil(ymax / h) * h;
  out.grid.dx_m = out.grid.dy_m = h;
  out.grid.nx = std::max(2, static_cast<int>(std::lround((xb - xa) / h)));
  out.grid.ny = std::max(2, static_cast<int>(std::lround((yb - ya) / h)));
  out.grid.x0_m = xa + 0.5 * h;
  out.grid.y0_m = ya + 0.5 * h;
  if (!area.polygon.empty()) {
    out.outside = rasterize_polygons(area.polygon, out.grid, proj.wkt(), "area.polygon");
    for (auto& o : out.outside) o = !o;
  }
  return out;
}

}  // namespace tideplan
