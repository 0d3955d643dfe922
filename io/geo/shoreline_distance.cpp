#include "io/geo/shoreline_distance.hpp"

#include <gdal_alg.h>
#include <gdal_priv.h>
#include <gdal_utils.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/errors.hpp"
#include "io/gdal_drivers.hpp"

namespace tideplan {

ShorelineDistance::ShorelineDistance(const std::filesystem::path& land_mask, const std::string& crs, double x0,
                                     double y0, double x1, double y1, double cell_m)
    : x0_(x0), y1_(y1), cell_(cell_m) {
  register_gdal_drivers();
  GDALDatasetH src = GDALOpen(land_mask.c_str(), GA_ReadOnly);
  if (!src) throw InputError(land_mask.string() + ": cannot read as a raster (expected a GDAL-readable land mask)");
  const std::string te[4] = {std::to_string(x0), std::to_string(y0), std::to_string(x1), std::to_string(y1)};
  const std::string tr = std::to_string(cell_m);
  std::vector<const char*> args{"-of", "MEM", "-t_srs", crs.c_str(), "-te", te[0].c_str(), te[1].c_str(),
                                te[2].c_str(), te[3].c_str(), "-tr", tr.c_str(), tr.c_str(), "-r", "near", nullptr};
  GDALWarpAppOptions* opts = GDALWarpAppOptionsNew(const_cast<char**>(args.data()), nullptr);
  int failed = 0;
  GDALDatasetH warped = GDALWarp("", nullptr, 1, &src, opts, &failed);
  GDALWarpAppOptionsFree(opts);
  GDALClose(src);
  if (!warped || failed) throw InputError(land_mask.string() + ": cannot warp the land mask to " + crs.substr(0, 40));
  width_ = GDALGetRasterXSize(warped);
  height_ = GDALGetRasterYSize(warped);
  GDALDriverH mem = GDALGetDriverByName("MEM");
  GDALDatasetH prox = GDALCreate(mem, "", width_, height_, 1, GDT_Float32, nullptr);
  double gt[6];
  GDALGetGeoTransform(warped, gt);
  GDALSetGeoTransform(prox, gt);
  GDALSetProjection(prox, GDALGetProjectionRef(warped));
  const char* popts[] = {"VALUES=1", "DISTUNITS=GEO", nullptr};
  const CPLErr err = GDALComputeProximity(GDALGetRasterBand(warped, 1), GDALGetRasterBand(prox, 1),
                                          const_cast<char**>(popts), nullptr, nullptr);
  distance_m_.resize(std::size_t(width_) * height_);
  const CPLErr rd = err == CE_None ? GDALRasterIO(GDALGetRasterBand(prox, 1), GF_Read, 0, 0, width_, height_,
                                                  distance_m_.data(), width_, height_, GDT_Float32, 0, 0)
                                   : err;
  GDALClose(prox);
  GDALClose(warped);
  if (rd != CE_None) throw InputError(land_mask.string() + ": cannot compute the distance to land");
  x0_ = gt[0], y1_ = gt[3], cell_ = gt[1];
}

double ShorelineDistance::at(double x, double y) const {
  const int c = std::clamp(int(std::floor((x - x0_) / cell_)), 0, width_ - 1);
  const int r = std::clamp(int(std::floor((y1_ - y) / cell_)), 0, height_ - 1);
  return distance_m_[std::size_t(r) * width_ + c];
}

}  // namespace tideplan
