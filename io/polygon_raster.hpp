#pragma once
// Polygons of an OGR-readable file (GeoJSON, GeoPackage, Shapefile, in any CRS) burnt into a
// mask on a PlaneGrid with GDAL's rasterizer: a node is inside when its cell centre is.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/plane_grid.hpp"

namespace tideplan {

// 1 where a node lies in a polygon of any layer. `key` names the scenario key in messages.
std::vector<std::uint8_t> rasterize_polygons(const std::filesystem::path& file, const PlaneGrid& grid,
                                             const std::string& crs_wkt, const std::string& key);

// The lon/lat extent (lon_min, lon_max, lat_min, lat_max) of a file's polygons, whatever the
// CRS of each layer (none = lon/lat).
void geographic_extent(const std::filesystem::path& file, const std::string& key, double extent[4]);

}  // namespace tideplan
