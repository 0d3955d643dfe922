#pragma once
// Pieces every tideplan artefact shares (docs/artefacts.md): CF-1.8 global attributes with
// provenance, the projected x/y axes with their CRS variable, and the time axis.
#include <string>
#include <vector>

#include "core/clock.hpp"
#include "core/grid/plane_grid.hpp"
#include "core/target.hpp"
#include "io/netcdf_file.hpp"

namespace tideplan {

struct Provenance {
  std::string stage;     // "tideplan-solve"
  std::string scenario;  // scenario name
  std::string title;
};

void write_global_attributes(NcFile& nc, const Provenance& p);
// Defines dims y, x, their coordinate variables and the scalar `crs` variable (CF
// grid_mapping with crs_wkt, and spatial_ref, which GDAL reads). Call write_plane_axes after
// end_definitions().
void define_plane_axes(NcFile& nc, const PlaneGrid& g, const std::string& crs_wkt);
void write_plane_axes(NcFile& nc, const PlaneGrid& g);
// Reads y, x (regular, either direction) and the CRS; `y_flipped` says the file's rows run
// north to south, which readers then reverse to tideplan's south-to-north order.
PlaneGrid read_plane_axes(const NcFile& nc, bool& y_flipped, std::string& crs_wkt,
                          const std::string& data_var);
// Defines a time axis (seconds since 1970, standard calendar) of the given dimension name.
void define_time_axis(NcFile& nc, const std::string& name, std::size_t length, const std::string& long_name);
// Marks a data variable as living on the projected grid.
void attach_grid_mapping(NcFile& nc, const std::string& var);
// A numeric global attribute the artefact must have (InputError naming it when missing).
double required_global_number(const NcFile& nc, const std::string& att);
// The target disc as global attributes target_x_m, target_y_m, target_radius_m.
void put_target_attributes(NcFile& nc, const TargetDisc& target);
TargetDisc read_target_attributes(const NcFile& nc);
// Names as an (item, length) character variable: written with the width of the longest
// (max_name), read back without their padding.
void put_text(NcFile& nc, const std::string& var, const std::vector<std::string>& names, std::size_t width);
std::vector<std::string> get_text(const NcFile& nc, const std::string& var);
std::size_t max_name(const std::vector<std::string>& names);

}  // namespace tideplan
