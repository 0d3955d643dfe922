#include "io/geo/projection.hpp"

#include <ogr_spatialref.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/errors.hpp"
#include "io/gdal_errors.hpp"

namespace tideplan {

Projection::Projection(const std::string& crs) {
  OGRSpatialReference target, geo;
  if (target.SetFromUserInput(crs.c_str()) != OGRERR_NONE || !target.IsProjected())
    throw InputError("CRS '" + crs.substr(0, 80) + "': expected a projected CRS such as EPSG:32629");
  geo.SetWellKnownGeogCS("WGS84");
  // Always lon, lat order, whatever the CRS's declared axis order.
  target.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  geo.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  char* wkt = nullptr;
  const char* options[] = {"FORMAT=WKT2_2019", nullptr};
  target.exportToWkt(&wkt, options);
  wkt_ = wkt ? wkt : "";
  CPLFree(wkt);
  forward_.reset(OGRCreateCoordinateTransformation(&geo, &target));
  inverse_.reset(OGRCreateCoordinateTransformation(&target, &geo));
  if (!forward_ || !inverse_) throw InputError("CRS '" + crs.substr(0, 80) + "': no transformation from WGS 84");
}

Projection::Projection(Projection&&) noexcept = default;
Projection::~Projection() = default;

std::string Projection::utm_zone_for(double lon, double lat) {
  const int zone = std::clamp(static_cast<int>(std::floor((lon + 180.0) / 6.0)) + 1, 1, 60);
  return "EPSG:" + std::to_string((lat >= 0 ? 32600 : 32700) + zone);
}

namespace {

// A failed transformation as one error: the first point that failed, its coordinates and
// GDAL's first message (the handler of io/gdal_errors.hpp kept it instead of printing one
// line a point).
void transform(OGRCoordinateTransformation& ct, std::size_t n, double* a, double* b, const char* what) {
  // One point, the common case in loops, allocates nothing.
  int one_ok = 0;
  double one_a = *a, one_b = *b;
  std::vector<int> many_ok(n > 1 ? n : 0, 0);
  std::vector<double> a0, b0;
  if (n > 1) a0.assign(a, a + n), b0.assign(b, b + n);
  int* ok = n > 1 ? many_ok.data() : &one_ok;
  if (ct.Transform(n, a, b, nullptr, ok)) return;
  std::size_t k = 0;
  while (k + 1 < n && ok[k]) ++k;
  char point[120];
  std::snprintf(point, sizeof point, " at point %zu of %zu (%.6g, %.6g)", k, n, n > 1 ? a0[k] : one_a,
                n > 1 ? b0[k] : one_b);
  const std::string gdal = take_gdal_error();
  throw std::runtime_error(std::string(what) + " failed" + point + (gdal.empty() ? "" : ": " + gdal));
}

}  // namespace

void Projection::to_plane(double lon, double lat, double& x, double& y) const {
  x = lon, y = lat;
  transform(*forward_, 1, &x, &y, "projection of lon/lat");
}

void Projection::to_geo(double x, double y, double& lon, double& lat) const {
  lon = x, lat = y;
  transform(*inverse_, 1, &lon, &lat, "inverse projection of x/y");
}

void Projection::to_plane(std::vector<double>& lon_x, std::vector<double>& lat_y) const {
  if (!lon_x.empty()) transform(*forward_, lon_x.size(), lon_x.data(), lat_y.data(), "projection of lon/lat");
}

void Projection::to_geo(std::vector<double>& x_lon, std::vector<double>& y_lat) const {
  if (!x_lon.empty()) transform(*inverse_, x_lon.size(), x_lon.data(), y_lat.data(), "inverse projection of x/y");
}

std::vector<double> Projection::grid_rotations_rad(const std::vector<double>& lon, const std::vector<double>& lat) const {
  std::vector<double> x0(lon), y0(lat), x1(lon), y1(lat);
  for (double& l : x1) l += 1e-5;  // as grid_rotation_rad: the image of a short step east
  to_plane(x0, y0);
  to_plane(x1, y1);
  std::vector<double> out(lon.size());
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = std::atan2(y1[k] - y0[k], x1[k] - x0[k]);
  return out;
}

double Projection::grid_rotation_rad(double lon, double lat) const {
  // The image of a short step east, 1e-5 degrees, in the plane.
  double x0, y0, x1, y1;
  to_plane(lon, lat, x0, y0);
  to_plane(lon + 1e-5, lat, x1, y1);
  return std::atan2(y1 - y0, x1 - x0);
}

}  // namespace tideplan
