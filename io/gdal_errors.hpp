#pragma once
// GDAL and PROJ report through CPLError, by default one stderr line per failure: a forecast
// with a bad latitude printed "ERROR 1: PROJ: utm: Invalid latitude" hundreds of times. The
// stages install this handler instead: nothing is printed, the first failure since the last
// take is kept, and the code that called GDAL turns it into one tideplan error that names
// the file, variable or point (io/geo/projection.cpp, the readers).
#include <string>

namespace tideplan {

// Once per process (stage_main); also keeps GDAL's warnings and debug messages as debug records.
void install_gdal_error_handler();

// The first GDAL/PROJ failure message since the last call ("" when none), and forgets it.
std::string take_gdal_error();

}  // namespace tideplan
