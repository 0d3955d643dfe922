#pragma once
// The one writer of GeoTIFFs: Cloud-Optimized GeoTIFFs through GDAL's COG driver
// (CreateCopy from an in-memory dataset), DEFLATE with the floating-point predictor, tiled,
// with overviews, north-up, NaN as nodata, band descriptions, units and metadata.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/grid/plane_grid.hpp"

namespace tideplan {

using RasterMetadata = std::map<std::string, std::string>;

struct RasterBand {
  std::vector<float> values;  // [y][x] in tideplan's order (row 0 south); NaN = nodata
  std::string description;    // e.g. the ISO departure time of a value-function layer
  RasterMetadata metadata;
};

struct GeoRaster {
  PlaneGrid grid;
  std::string crs_wkt;
  std::string units;  // of every band: "s", "h", "1"
  std::vector<RasterBand> bands;
  RasterMetadata metadata;  // dataset metadata: provenance, time origin
  // Overview resampling: AVERAGE for continuous maps, NEAREST for masks.
  std::string overview_resampling = "AVERAGE";
};

// Atomically (temporary name, then rename).
void write_cloud_optimized_geotiff(const std::filesystem::path& path, const GeoRaster& raster);

// GDAL's geotransform of a tideplan grid, north-up: rows run north to south in the file.
std::vector<double> north_up_geotransform(const PlaneGrid& g);

}  // namespace tideplan
