#pragma once
// Delft3D-FLOW NetCDF map files (docs/formats.md): cell centres XZ/YZ, staggered U1/V1 along
// the grid directions, ALFAS, KCS, time-varying KFU/KFV wet flags, S1, DPS0 (or DPS).
#include <memory>

#include "io/readers/forecast_reader.hpp"

namespace tideplan {

std::unique_ptr<ForecastReader> open_delft3d(const std::filesystem::path& file, const ForecastSpec& spec);

}  // namespace tideplan
