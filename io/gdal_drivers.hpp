#pragma once
// GDAL's drivers registered once per process, whoever asks first: GDALAllRegister is not safe to
// run on two threads at once (the export writes its GeoTIFFs two at a time, and registering in
// each of them crashed one run in three), and calling it at every raster or file is needless.
namespace tideplan {

void register_gdal_drivers();

}  // namespace tideplan
