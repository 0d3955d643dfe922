#pragma once
// Polygons of an OGR-readable file (GeoJSON, GeoPackage, Shapefile, in any CRS) burnt into a
// mask on a PlaneGrid with GDAL's rasterizer: a node is inside when its cell centre is.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/grid/plane_grid.hpp"

namespace tideplan {

// 1 where a node lies in a polygon of any layer. `key` names the scenario key in messages.
std::vector<std::uint8_t> rasterize_polygons(const std::filesystem::path& file, const PlaneGrid& grid,
                                             const std::string& crs_wkt, const std::string& key);

// The water clearance of the polygons (core/flow/water_clearance.hpp): signed distance (m) from
// each node to their boundary, > 0 outside them, measured by GDAL on a raster several times
// finer than the grid (rasterize, then GDALComputeProximity to land and to water), so the
// shoreline lies within a fine cell of the polygons' edges. Held at +-max_distance_m beyond.
std::vector<float> polygon_clearance(const std::filesystem::path& file, const PlaneGrid& grid,
                                     const std::string& crs_wkt, const std::string& key, double max_distance_m);

// The lon/lat extent (lon_min, lon_max, lat_min, lat_max) of a file's polygons, whatever the
// CRS of each layer (none = lon/lat).
void geographic_extent(const std::filesystem::path& file, const std::string& key, double extent[4]);

}  // namespace tideplan
