#include "io/scenario/operational_area.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/errors.hpp"
#include "io/geo/polygon_raster.hpp"
#include "io/geo/projection.hpp"

namespace tideplan {

namespace {

// The grid's CRS and extent in it, snapped to multiples of the resolution.
struct GridLayout {
  std::string crs;
  double xa = 0, xb = 0, ya = 0, yb = 0, h = 1;
  // Node counts as doubles: a resolution far too fine gives counts no int holds (or none
  // at all: infinity then).
  double nx() const { return count(xa, xb); }
  double ny() const { return count(ya, yb); }
  double count(double a, double b) const {
    const double n = std::round((b - a) / h);
    return std::isfinite(n) ? std::max(2.0, n) : HUGE_VAL;
  }
};

GridLayout layout(const AreaSpec& area, const double model_extent[4]) {
  double box[4] = {area.lon_min, area.lon_max, area.lat_min, area.lat_max};
  const bool has_box = area.lon_max > area.lon_min && area.lat_max > area.lat_min;
  if (!area.polygon.empty()) geographic_extent(area.polygon, "area.polygon", box);
  else if (!has_box) std::copy(model_extent, model_extent + 4, box);
  GridLayout out;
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
  out.h = h;
  out.xa = std::floor(xmin / h) * h, out.xb = std::ceil(xmax / h) * h;
  out.ya = std::floor(ymin / h) * h, out.yb = std::ceil(ymax / h) * h;
  return out;
}

}  // namespace

OperationalGridSize operational_grid_size(const AreaSpec& area, const double model_extent[4]) {
  const GridLayout l = layout(area, model_extent);
  return {l.nx(), l.ny()};
}

OperationalArea make_operational_area(const AreaSpec& area, const double model_extent[4]) {
  const GridLayout l = layout(area, model_extent);
  // A count past what an int holds would wrap into a wrong grid: refused instead.
  if (!(l.nx() <= kMaxNodesPerSide && l.ny() <= kMaxNodesPerSide)) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "key 'area.resolution_m': a grid of %.3g x %.3g nodes at %g m, more than %d along "
                  "a side (expected a coarser resolution or a smaller area)", l.nx(), l.ny(), l.h, kMaxNodesPerSide);
    throw InputError(buf);
  }
  OperationalArea out;
  out.crs = l.crs;
  const Projection proj(out.crs);
  const double h = l.h;
  out.grid.dx_m = out.grid.dy_m = h;
  out.grid.nx = static_cast<int>(l.nx());
  out.grid.ny = static_cast<int>(l.ny());
  out.grid.x0_m = l.xa + 0.5 * h;
  out.grid.y0_m = l.ya + 0.5 * h;
  if (!area.polygon.empty()) {
    out.outside = rasterize_polygons(area.polygon, out.grid, proj.wkt(), "area.polygon");
    for (auto& o : out.outside) o = !o;
  }
  return out;
}

void model_geographic_extent(const ModelGrid& g, double extent[4]) {
  extent[0] = extent[2] = 1e300;
  extent[1] = extent[3] = -1e300;
  for (std::size_t p = 0; p < g.size(); ++p) {
    if (!g.in_domain[p]) continue;
    extent[0] = std::min(extent[0], g.lon_deg[p]), extent[1] = std::max(extent[1], g.lon_deg[p]);
    extent[2] = std::min(extent[2], g.lat_deg[p]), extent[3] = std::max(extent[3], g.lat_deg[p]);
  }
  if (extent[0] > extent[1]) throw InputError("forecast: the model has no active cell");
}

}  // namespace tideplan
