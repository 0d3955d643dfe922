#pragma once
// CF-conventions NetCDF (docs/formats.md): variables found by standard_name (or named in
// forecast.variables): eastward_/northward_sea_water_velocity, or sea_water_x_/y_velocity with
// a grid angle; 1-D or 2-D longitude/latitude (the `coordinates` attribute or coordinate
// variables); an optional depth axis; sea_surface_height and sea_floor_depth_below_geoid.
// Missing values mark land and dry cells.
#include <memory>

#include "io/readers/forecast_reader.hpp"

namespace tideplan {

std::unique_ptr<ForecastReader> open_cf_generic(const std::filesystem::path& file, const ForecastSpec& spec);

}  // namespace tideplan
