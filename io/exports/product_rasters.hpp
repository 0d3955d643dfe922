#pragma once
// The exported maps as rasters (docs/artefacts.md, "Exports"): value.tif from value.nc, and
// deploy_time.tif, time_to_target.tif, arrival_time.tif, velocity_gain.tif and per rendezvous
// pair <plan>_<follower>_band.tif and _tr.tif from maps.nc, each with its QGIS style. Times
// are hours since the window start (TIME_ORIGIN), so that float32 keeps them to the second.
#include <string>
#include <vector>

#include "core/value_function.hpp"
#include "io/exports/geotiff_writer.hpp"
#include "io/artefacts/maps_artefact.hpp"
#include "io/exports/qgis_style.hpp"

namespace tideplan {

struct ProductRaster {
  std::string file;  // "deploy_time.tif"
  GeoRaster raster;
  RasterStyle style;
};

// One band per departure time (description = ISO time), seconds; NaN where V is unreachable.
ProductRaster value_raster(const std::string& file, const ValueFunction& v, const std::string& crs_wkt);
// One GeoTIFF per map layer with a raster title: <name>.tif (times in hours since
// `time_origin`).
std::vector<ProductRaster> map_layer_rasters(const MapsArtefact& m, UtcSeconds time_origin);
std::vector<ProductRaster> rendezvous_rasters(const MapsArtefact& m, UtcSeconds time_origin);
// With travel depths: depth_by_departure.tif, the depth to dive to, a band per departure.
std::vector<ProductRaster> depth_rasters(const MapsArtefact& m);

// "auv 2" -> "auv-2": file-name safe.
std::string file_name_part(std::string text);
// "same-time", "auv 2" -> "same-time_auv-2".
std::string file_stem(const std::string& plan, const std::string& vehicle);

}  // namespace tideplan
