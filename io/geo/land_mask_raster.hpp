#pragma once
// A land/water raster in longitude/latitude (GDAL-readable, e.g. the GSHHG 1 arc-second
// GeoTIFF of scenarios/sado): nonzero = land.
#include <cstdint>
#include <filesystem>
#include <vector>

namespace tideplan {

class LandMaskRaster {
 public:
  // InputError naming the file when GDAL cannot read it or it is not a north-up raster.
  explicit LandMaskRaster(const std::filesystem::path& path);
  bool covers(double lon_deg, double lat_deg) const;
  bool land_at(double lon_deg, double lat_deg) const;  // false outside the raster

 private:
  int width_ = 0, height_ = 0;
  double transform_[6] = {0, 1, 0, 0, 0, -1};
  std::vector<std::uint8_t> land_;
};

}  // namespace tideplan
