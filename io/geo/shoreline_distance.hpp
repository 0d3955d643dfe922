#pragma once
// Distance (m) from any point to the nearest land of a lon/lat land mask, in a projected
// CRS: GDAL warps the mask to the plane (nearest neighbour, fine cells) and computes the
// proximity raster (GDALComputeProximity). Smooth at sub-cell scale, unlike a distance
// measured between model cell centres.
#include <filesystem>
#include <string>
#include <vector>

namespace tideplan {

class ShorelineDistance {
 public:
  // The plane box [x0, x1] x [y0, y1] (m) at `cell_m`; InputError when the mask is unreadable.
  ShorelineDistance(const std::filesystem::path& land_mask, const std::string& crs, double x0, double y0,
                    double x1, double y1, double cell_m);
  double at(double x_m, double y_m) const;  // 0 on land; clamped at the box's edge

 private:
  int width_ = 0, height_ = 0;
  double x0_ = 0, y1_ = 0, cell_ = 1;
  std::vector<float> distance_m_;
};

}  // namespace tideplan
