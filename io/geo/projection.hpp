#pragma once
// The one place where coordinates change reference system: WGS 84 lon/lat <-> the
// scenario's projected CRS, through GDAL/PROJ.
#include <memory>
#include <string>
#include <vector>

class OGRCoordinateTransformation;

namespace tideplan {

class Projection {
 public:
  // "EPSG:32629", "+proj=..." or WKT; InputError when GDAL cannot make sense of it.
  explicit Projection(const std::string& crs);
  Projection(const Projection&) = delete;
  Projection(Projection&&) noexcept;
  ~Projection();

  // The UTM zone of a position, as "EPSG:326zz" (north) or "EPSG:327zz" (south).
  static std::string utm_zone_for(double lon_deg, double lat_deg);

  const std::string& wkt() const { return wkt_; }
  void to_plane(double lon, double lat, double& x, double& y) const;
  void to_geo(double x, double y, double& lon, double& lat) const;
  // In place: (lon, lat) arrays become (x, y), and back.
  void to_plane(std::vector<double>& lon_x, std::vector<double>& lat_y) const;
  void to_geo(std::vector<double>& x_lon, std::vector<double>& y_lat) const;
  // Angle (radians, counter-clockwise) from grid east (the x axis) to true east at a position,
  // i.e. the direction of true east in the plane: a vector given east/north is rotated by
  // plus this to get grid x/y components (pinned by tests/test_regrid_delft3d.cpp).
  double grid_rotation_rad(double lon, double lat) const;
  // The same at many positions, in two batched transformations.
  std::vector<double> grid_rotations_rad(const std::vector<double>& lon, const std::vector<double>& lat) const;

 private:
  std::string wkt_;
  std::unique_ptr<OGRCoordinateTransformation> forward_, inverse_;
};

}  // namespace tideplan
