#include "io/readers/cf_variable.hpp"

#include <cmath>

namespace tideplan {

double CfPacking::unpack(double stored) const {
  if (std::isnan(stored)) return stored;
  if (fill_value && stored == *fill_value) return std::numeric_limits<double>::quiet_NaN();
  for (double m : missing_values)
    if (stored == m) return std::numeric_limits<double>::quiet_NaN();
  if (stored < valid_min || stored > valid_max) return std::numeric_limits<double>::quiet_NaN();
  return stored * scale_factor + add_offset;
}

CfPacking read_cf_packing(const NcFile& file, const std::string& variable) {
  CfPacking p;
  if (auto s = file.number_att(variable, "scale_factor")) p.scale_factor = *s;
  if (auto o = file.number_att(variable, "add_offset")) p.add_offset = *o;
  p.missing_values = file.numbers_att(variable, "missing_value");
  const int var = file.var(variable);
  nc_type type;
  file.check(nc_inq_vartype(file.id(), var, &type), "type of '" + variable + "'", true);
  if (const auto f = file.number_att(variable, "_FillValue")) {
    p.fill_value = *f;
  } else if (type != NC_CHAR && type != NC_STRING && type != NC_BYTE && type != NC_UBYTE) {
    // CF: without _FillValue, the library's default fill of the type marks unwritten
    // values (bytes have no default, since every value is plausible data).
    double fill = 0;
    if (type == NC_DOUBLE) fill = NC_FILL_DOUBLE;
    else if (type == NC_FLOAT) fill = static_cast<double>(static_cast<float>(NC_FILL_FLOAT));
    else if (type == NC_INT) fill = NC_FILL_INT;
    else if (type == NC_SHORT) fill = NC_FILL_SHORT;
    else if (type == NC_USHORT) fill = NC_FILL_USHORT;
    else if (type == NC_UINT) fill = NC_FILL_UINT;
    else if (type == NC_INT64) fill = static_cast<double>(NC_FILL_INT64);
    else if (type == NC_UINT64) fill = static_cast<double>(NC_FILL_UINT64);
    p.fill_value = fill;
  }
  const auto range = file.numbers_att(variable, "valid_range");
  if (range.size() == 2) {
    p.valid_min = range[0];
    p.valid_max = range[1];
  } else if (!range.empty()) {
    file.fail("variable '" + variable + "': valid_range must have 2 values");
  }
  if (auto lo = file.number_att(variable, "valid_min")) p.valid_min = *lo;
  if (auto hi = file.number_att(variable, "valid_max")) p.valid_max = *hi;
  return p;
}

std::vector<double> read_cf_doubles(const NcFile& file, const std::string& variable,
                                    const std::vector<std::size_t>& start,
                                    const std::vector<std::size_t>& count) {
  const CfPacking packing = read_cf_packing(file, variable);
  const int var = file.var(variable);
  std::vector<double> out;
  if (start.empty()) {
    std::size_t n = 1;
    for (auto s : file.var_shape(variable)) n *= s;
    out.resize(n);
    file.check(nc_get_var_double(file.id(), var, out.data()), "reading '" + variable + "'", true);
  } else {
    std::size_t n = 1;
    for (auto c : count) n *= c;
    out.resize(n);
    file.check(nc_get_vara_double(file.id(), var, start.data(), count.data(), out.data()),
               "reading '" + variable + "'", true);
  }
  for (double& v : out) v = packing.unpack(v);
  return out;
}

std::vector<float> read_cf_floats(const NcFile& file, const std::string& variable,
                                  const std::vector<std::size_t>& start,
                                  const std::vector<std::size_t>& count) {
  // Read as float directly (half the memory traffic of doubles); markers are compared after
  // the same conversion, so a fill value still matches exactly.
  const int var = file.var(variable);
  nc_type type;
  file.check(nc_inq_vartype(file.id(), var, &type), "type of '" + variable + "'", true);
  if (type == NC_DOUBLE || type == NC_INT64 || type == NC_UINT64) {  // may not fit a float
    const std::vector<double> d = read_cf_doubles(file, variable, start, count);
    return std::vector<float>(d.begin(), d.end());
  }
  const CfPacking packing = read_cf_packing(file, variable);
  std::size_t n = 1;
  for (auto c : start.empty() ? file.var_shape(variable) : count) n *= c;
  std::vector<float> out(n);
  if (start.empty())
    file.check(nc_get_var_float(file.id(), var, out.data()), "reading '" + variable + "'", true);
  else
    file.check(nc_get_vara_float(file.id(), var, start.data(), count.data(), out.data()),
               "reading '" + variable + "'", true);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const bool has_fill = packing.fill_value.has_value();
  const float fill = has_fill ? static_cast<float>(*packing.fill_value) : 0.0f;
  std::vector<float> missing;
  for (double m : packing.missing_values) missing.push_back(static_cast<float>(m));
  const float lo = static_cast<float>(packing.valid_min), hi = static_cast<float>(packing.valid_max);
  const bool scaled = packing.scale_factor != 1 || packing.add_offset != 0;
  for (float& v : out) {
    bool bad = (has_fill && v == fill) || v < lo || v > hi;
    for (float m : missing) bad = bad || v == m;
    if (bad) v = nan;
    else if (scaled) v = static_cast<float>(v * packing.scale_factor + packing.add_offset);
  }
  return out;
}

}  // namespace tideplan
