#pragma once
// The CF grid-mapping attributes of a CRS (grid_mapping_name and its parameters, CF-1.8
// appendix F), so that CF tools that do not read WKT (xarray's cf accessors, Panoply, cf-checker)
// know the projection; crs_wkt stays the full definition.
#include <string>

#include "io/netcdf_file.hpp"

namespace tideplan {

// Writes the attributes on `var` (define mode). A CRS with no CF mapping tideplan knows of
// (only its WKT then) gets none: returns false.
bool put_cf_grid_mapping(NcFile& nc, const std::string& var, const std::string& crs_wkt);

}  // namespace tideplan
