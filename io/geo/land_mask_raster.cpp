#include "io/geo/land_mask_raster.hpp"

#include <gdal_priv.h>

#include <cmath>
#include <memory>

#include "core/errors.hpp"
#include "io/gdal_drivers.hpp"

namespace tideplan {

LandMaskRaster::LandMaskRaster(const std::filesystem::path& path) {
  register_gdal_drivers();
  std::unique_ptr<GDALDataset> ds(GDALDataset::Open(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
  if (!ds) throw InputError(path.string() + ": cannot read as a raster (expected a GDAL-readable land mask)");
  if (ds->GetGeoTransform(transform_) != CE_None || transform_[2] != 0 || transform_[4] != 0 || transform_[5] >= 0)
    throw InputError(path.string() + ": expected a north-up raster with a geotransform in longitude/latitude");
  width_ = ds->GetRasterXSize();
  height_ = ds->GetRasterYSize();
  land_.resize(std::size_t(width_) * height_);
  if (ds->GetRasterBand(1)->RasterIO(GF_Read, 0, 0, width_, height_, land_.data(), width_, height_, GDT_Byte, 0, 0) != CE_None)
    throw InputError(path.string() + ": cannot read band 1");
}

bool LandMaskRaster::covers(double lon, double lat) const {
  const double c = (lon - transform_[0]) / transform_[1], r = (lat - transform_[3]) / transform_[5];
  return c >= 0 && r >= 0 && c < width_ && r < height_;
}

bool LandMaskRaster::land_at(double lon, double lat) const {
  if (!covers(lon, lat)) return false;
  const int c = int(std::floor((lon - transform_[0]) / transform_[1]));
  const int r = int(std::floor((lat - transform_[3]) / transform_[5]));
  return land_[std::size_t(r) * width_ + c] != 0;
}

}  // namespace tideplan
