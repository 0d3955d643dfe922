#include "io/artefacts/cf_grid_mapping.hpp"

#include <ogr_spatialref.h>

#include <cstring>

namespace tideplan {

bool put_cf_grid_mapping(NcFile& nc, const std::string& var, const std::string& crs_wkt) {
  OGRSpatialReference srs;
  if (crs_wkt.empty() || srs.importFromWkt(crs_wkt.c_str()) != OGRERR_NONE) return false;
  auto ellipsoid = [&] {
    nc.put_att(var, "semi_major_axis", srs.GetSemiMajor());
    nc.put_att(var, "inverse_flattening", srs.GetInvFlattening());
    nc.put_att(var, "longitude_of_prime_meridian", srs.GetPrimeMeridian());
  };
  if (srs.IsGeographic()) {
    nc.put_att(var, "grid_mapping_name", "latitude_longitude");
    ellipsoid();
    return true;
  }
  const char* method = srs.GetAttrValue("PROJECTION");
  if (!method) return false;
  if (std::strcmp(method, SRS_PT_TRANSVERSE_MERCATOR) == 0) {
    nc.put_att(var, "grid_mapping_name", "transverse_mercator");
    nc.put_att(var, "scale_factor_at_central_meridian", srs.GetNormProjParm(SRS_PP_SCALE_FACTOR, 1.0));
    nc.put_att(var, "longitude_of_central_meridian", srs.GetNormProjParm(SRS_PP_CENTRAL_MERIDIAN, 0.0));
    nc.put_att(var, "latitude_of_projection_origin", srs.GetNormProjParm(SRS_PP_LATITUDE_OF_ORIGIN, 0.0));
  } else if (std::strcmp(method, SRS_PT_LAMBERT_CONFORMAL_CONIC_2SP) == 0) {
    nc.put_att(var, "grid_mapping_name", "lambert_conformal_conic");
    nc.put_att(var, "standard_parallel", std::vector<double>{srs.GetNormProjParm(SRS_PP_STANDARD_PARALLEL_1, 0.0),
                                                             srs.GetNormProjParm(SRS_PP_STANDARD_PARALLEL_2, 0.0)});
    nc.put_att(var, "longitude_of_central_meridian", srs.GetNormProjParm(SRS_PP_CENTRAL_MERIDIAN, 0.0));
    nc.put_att(var, "latitude_of_projection_origin", srs.GetNormProjParm(SRS_PP_LATITUDE_OF_ORIGIN, 0.0));
  } else if (std::strcmp(method, SRS_PT_OBLIQUE_STEREOGRAPHIC) == 0) {
    // CF's "stereographic" with the origin's latitude: what GDAL writes for EPSG:28992 too.
    nc.put_att(var, "grid_mapping_name", "stereographic");
    nc.put_att(var, "scale_factor_at_projection_origin", srs.GetNormProjParm(SRS_PP_SCALE_FACTOR, 1.0));
    nc.put_att(var, "longitude_of_projection_origin", srs.GetNormProjParm(SRS_PP_CENTRAL_MERIDIAN, 0.0));
    nc.put_att(var, "latitude_of_projection_origin", srs.GetNormProjParm(SRS_PP_LATITUDE_OF_ORIGIN, 0.0));
  } else {
    return false;
  }
  nc.put_att(var, "false_easting", srs.GetNormProjParm(SRS_PP_FALSE_EASTING, 0.0));
  nc.put_att(var, "false_northing", srs.GetNormProjParm(SRS_PP_FALSE_NORTHING, 0.0));
  ellipsoid();
  return true;
}

}  // namespace tideplan
