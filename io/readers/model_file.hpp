#pragma once
// Checks and small readers every model layout shares, so that a reader's errors read alike:
// the file, the variable, and what was expected.
#include <string>
#include <vector>

#include "core/clock.hpp"
#include "core/flow/water_column.hpp"
#include "io/netcdf_file.hpp"

namespace tideplan {

// InputError unless `variable` exists with exactly these dimension lengths; `expected`
// describes them for the message, e.g. "(time, N, M) = (145, 200, 300)".
void require_shape(const NcFile& file, const std::string& variable,
                   const std::vector<std::size_t>& lengths, const std::string& expected);
// CF times, strictly increasing (InputError naming the first repeated or decreasing time).
std::vector<UtcSeconds> read_model_times(const NcFile& file, const std::string& variable);
// The global `source`, `comment` or `title` attribute says "synthetic".
bool says_synthetic(const NcFile& file);
// forecast.current_layer as a CurrentLayer.
CurrentLayer parse_current_layer(const std::string& text);
// InputError unless the variable's `units` are degrees (or it has none).
void require_degrees(const NcFile& file, const std::string& variable, const std::string& axis);

// A model's cell positions and grid angles as every reader delivers them: lon/lat in degrees
// and angles from true east (radians). With forecast.crs empty, `x_var`/`y_var` must already
// be lon/lat in degrees. With forecast.crs set (a model run on Cartesian coordinates, as
// Delft3D and ROMS can be), they are metres in that CRS and the angles, which such models
// measure from the CRS's x axis, are turned to true east by the meridian convergence.
// NaN positions (no cell there) stay NaN; an empty `angle_rad` means there are no angles.
void model_positions_to_geographic(const NcFile& file, const std::string& x_var, const std::string& y_var,
                                   const std::string& crs, std::vector<double>& x_lon, std::vector<double>& y_lat,
                                   std::vector<double>& angle_rad);
// InputError naming the variable and the value's index at the first finite position that is
// no longitude (-360..360) or latitude (-90..90): refused before PROJ fails on it point by point.
void require_geographic(const NcFile& file, const std::string& lon_var, const std::string& lat_var,
                        const std::vector<double>& lon, const std::vector<double>& lat);
std::string shape_text(const std::vector<std::size_t>& lengths);

// "time 2018-09-10T01:00Z, row 12, col 40" for messages.
std::string cell_text(UtcSeconds t, int row, int col, const char* row_name = "row",
                      const char* col_name = "col");

}  // namespace tideplan
