#pragma once
// CF time coordinates: "<seconds|minutes|hours|days> since <ISO date>" in the standard,
// gregorian or proleptic_gregorian calendar (the same for dates after 1582). Anything else
// is an InputError naming the file and variable.
#include <string>
#include <vector>

#include "core/clock.hpp"

namespace tideplan {

struct CfTimeUnits {
  double seconds_per_unit = 1;
  UtcSeconds epoch = 0;
};

CfTimeUnits parse_cf_time_units(const std::string& units, const std::string& calendar,
                                const std::string& context);

// The units tideplan writes into its own artefacts.
inline constexpr const char* kArtefactTimeUnits = "seconds since 1970-01-01T00:00:00Z";

// Reads a CF time variable of a NetCDF file as UTC seconds.
class NcFile;
std::vector<UtcSeconds> read_cf_times(const NcFile& file, const std::string& variable);

}  // namespace tideplan
