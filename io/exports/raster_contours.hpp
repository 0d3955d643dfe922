#pragma once
// Vector outlines of grid fields with GDAL: contour lines and the polygons between contour
// levels (GDALContourGenerateEx, with an explicit nodata value for unreachable cells), and
// the polygons of a mask (GDALPolygonize). Coordinates are those of the grid's CRS.
#include <cstdint>
#include <memory>
#include <vector>

#include <ogr_geometry.h>

#include "core/grid/plane_grid.hpp"

namespace tideplan {

struct ContourFeature {
  double level_min = 0, level_max = 0;  // equal for a line
  std::unique_ptr<OGRGeometry> geometry;
};

// `values` [y][x] in tideplan's order, NaN = no data. Lines at each level, or polygons of the
// regions between consecutive levels (below the first and above the last included).
std::vector<ContourFeature> contour_features(const PlaneGrid& g, const std::vector<float>& values,
                                             const std::vector<double>& levels, bool polygons);

// One polygon (or multipolygon part) per connected region where mask != 0.
std::vector<std::unique_ptr<OGRGeometry>> mask_polygons(const PlaneGrid& g, const std::vector<std::uint8_t>& mask);

}  // namespace tideplan
