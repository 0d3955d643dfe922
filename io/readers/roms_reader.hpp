#pragma once
// ROMS history/averages files (docs/formats.md): lon_rho/lat_rho, u and v on the u- and
// v-points of the C-grid along xi/eta, angle (radians), mask_rho/_u/_v, wetdry_mask_* when
// wetting and drying is on, zeta, h, ocean_time, and s_rho layers.
#include <memory>

#include "io/readers/forecast_reader.hpp"

namespace tideplan {

std::unique_ptr<ForecastReader> open_roms(const std::filesystem::path& file, const ForecastSpec& spec);

}  // namespace tideplan
