#pragma once
// Reading a NetCDF variable as CF says to interpret it. netCDF-C returns stored values as
// they are; this is the one place where packing (scale_factor, add_offset) and missing data
// (_FillValue, missing_value, valid_range, valid_min, valid_max) are applied.
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "io/netcdf_file.hpp"

namespace tideplan {

struct CfPacking {
  double scale_factor = 1, add_offset = 0;
  std::optional<double> fill_value;  // _FillValue, or netCDF's default fill of the type
  std::vector<double> missing_values;
  double valid_min = -std::numeric_limits<double>::infinity();
  double valid_max = std::numeric_limits<double>::infinity();

  // A stored value as a physical one, NaN when it marks missing data. CF compares fill,
  // missing and valid limits with the packed (stored) value, before unpacking.
  double unpack(double stored) const;
};

CfPacking read_cf_packing(const NcFile& file, const std::string& variable);

// The whole variable (empty start/count) or a hyperslab, unpacked; NaN where missing.
std::vector<double> read_cf_doubles(const NcFile& file, const std::string& variable,
                                    const std::vector<std::size_t>& start = {},
                                    const std::vector<std::size_t>& count = {});
std::vector<float> read_cf_floats(const NcFile& file, const std::string& variable,
                                  const std::vector<std::size_t>& start = {},
                                  const std::vector<std::size_t>& count = {});

}  // namespace tideplan
