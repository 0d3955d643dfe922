#include "io/geo/projection.hpp"

#include <ogr_spatialref.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/errors.hpp"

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

void Projection::to_plane(double lon, double lat, double& x, double& y) const {
  x = lon, y = lat;
  if (!forward_->Transform(1, &x, &y)) throw std::runtime_error("projection of a lon/lat point failed");
}

void Projection::to_geo(double x, double y, double& lon, double& lat) const {
  lon = x, lat = y;
  if (!inverse_->Transform(1, &lon, &lat)) throw std::runtime_error("inverse projection failed");
}

void Projection::to_plane(std::vector<double>& lon_x, std::vector<double>& lat_y) const {
  if (lon_x.empty()) return;
  if (!forward_->Transform(lon_x.size(), lon_x.data(), lat_y.data()))
    throw std::runtime_error("projection of lon/lat arrays failed");
}

void Projection::to_geo(std::vector<double>& x_lon, std::vector<double>& y_lat) const {
  if (x_lon.empty()) return;
  if (!inverse_->Transform(x_lon.size(), x_lon.data(), y_lat.data()))
    throw std::runtime_error("inverse projection of x/y arrays failed");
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
