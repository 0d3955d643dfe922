#include "io/readers/model_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/errors.hpp"
#include "io/cf_time.hpp"
#include "io/geo/projection.hpp"
#include "io/scenario/scenario.hpp"

namespace tideplan {

std::string shape_text(const std::vector<std::size_t>& lengths) {
  std::string s = "(";
  for (std::size_t k = 0; k < lengths.size(); ++k) s += (k ? ", " : "") + std::to_string(lengths[k]);
  return s + ")";
}

void require_shape(const NcFile& file, const std::string& variable,
                   const std::vector<std::size_t>& lengths, const std::string& expected) {
  file.var(variable);
  const auto shape = file.var_shape(variable);
  if (shape != lengths)
    file.fail("variable '" + variable + "' has shape " + shape_text(shape) + ", expected " + expected);
}

std::vector<UtcSeconds> read_model_times(const NcFile& file, const std::string& variable) {
  if (file.var_dims(variable).size() != 1) file.fail("variable '" + variable + "' must be 1-D (time)");
  const std::vector<UtcSeconds> t = read_cf_times(file, variable);
  if (t.empty()) file.fail("variable '" + variable + "' holds no times");
  for (std::size_t k = 1; k < t.size(); ++k) {
    if (t[k] == t[k - 1])
      file.fail("variable '" + variable + "' repeats the time " + format_iso8601(t[k]) + " (index " +
                std::to_string(k) + "); expected strictly increasing times");
    if (!(t[k] > t[k - 1]))
      file.fail("variable '" + variable + "' goes back in time at index " + std::to_string(k) + " (" +
                format_iso8601(t[k]) + " after " + format_iso8601(t[k - 1]) +
                "); expected strictly increasing times");
  }
  return t;
}

bool says_synthetic(const NcFile& file) {
  for (const char* att : {"source", "comment", "title"}) {
    std::string s = file.text_att("", att).value_or("");
    std::transform(s.begin(), s.end(), s.begin(), ::tolower);
    if (s.find("synthetic") != std::string::npos) return true;
  }
  return false;
}

CurrentLayer parse_current_layer(const std::string& text) {
  CurrentLayer l;
  if (text == "surface") l.kind = CurrentLayer::Kind::surface;
  else if (text == "depth_average") l.kind = CurrentLayer::Kind::depth_average;
  else if (const auto d = parse_depth_m(text)) l.kind = CurrentLayer::Kind::depth, l.depth_m = *d;
  else throw InputError("forecast.current_layer: '" + text + "' (expected surface, depth_average or a depth such as 5m)");
  return l;
}

void require_degrees(const NcFile& file, const std::string& variable, const std::string& axis) {
  const auto units = file.text_att(variable, "units");
  if (!units) return;
  std::string u = *units;
  std::transform(u.begin(), u.end(), u.begin(), ::tolower);
  if (u.rfind("degree", 0) != 0)
    file.fail("variable '" + variable + "' has units '" + *units + "', expected " + axis +
              " in degrees (degrees_" + (axis == "longitude" ? "east" : "north") +
              "); for a model on projected coordinates, set forecast.crs to the CRS of its x/y");
}

void require_geographic(const NcFile& file, const std::string& x_var, const std::string& y_var,
                        const std::vector<double>& lon, const std::vector<double>& lat) {
  for (std::size_t p = 0; p < lon.size(); ++p) {
    if (!std::isfinite(lon[p]) || !std::isfinite(lat[p])) continue;  // no cell there
    char value[160];
    if (lat[p] < -90 || lat[p] > 90) {
      std::snprintf(value, sizeof value, "' at index %zu (of %zu) gives latitude %.6g: expected -90 to 90 degrees",
                    p, lat.size(), lat[p]);
      file.fail("variable '" + y_var + value);
    }
    if (lon[p] < -360 || lon[p] > 360) {
      std::snprintf(value, sizeof value, "' at index %zu (of %zu) gives longitude %.6g: expected -360 to 360 degrees",
                    p, lon.size(), lon[p]);
      file.fail("variable '" + x_var + value);
    }
  }
}

void model_positions_to_geographic(const NcFile& file, const std::string& x_var, const std::string& y_var,
                                   const std::string& crs, std::vector<double>& x_lon, std::vector<double>& y_lat,
                                   std::vector<double>& angle_rad) {
  if (crs.empty()) {
    require_degrees(file, x_var, "longitude");
    require_degrees(file, y_var, "latitude");
    require_geographic(file, x_var, y_var, x_lon, y_lat);
    return;
  }
  for (const std::string& v : {x_var, y_var}) {
    std::string u = file.text_att(v, "units").value_or("");
    std::transform(u.begin(), u.end(), u.begin(), ::tolower);
    if (u.rfind("degree", 0) == 0)
      file.fail("variable '" + v + "' is in degrees, but forecast.crs (" + crs.substr(0, 40) +
                ") says the model's x/y are projected; leave forecast.crs empty for a model in lon/lat");
  }
  const Projection model(crs);
  std::vector<std::size_t> at;
  std::vector<double> lon, lat;
  for (std::size_t p = 0; p < x_lon.size(); ++p)
    if (std::isfinite(x_lon[p]) && std::isfinite(y_lat[p])) {
      at.push_back(p);
      lon.push_back(x_lon[p]);
      lat.push_back(y_lat[p]);
    }
  try {
    model.to_geo(lon, lat);
  } catch (const std::runtime_error& e) {  // x/y beyond what the CRS can take
    file.fail("variables '" + x_var + "'/'" + y_var + "' in forecast.crs: " + e.what());
  }
  const std::vector<double> true_east = model.grid_rotations_rad(lon, lat);
  for (std::size_t k = 0; k < at.size(); ++k) {
    x_lon[at[k]] = lon[k];
    y_lat[at[k]] = lat[k];
    if (!angle_rad.empty()) angle_rad[at[k]] -= true_east[k];  // x axis to xi, less x axis to true east
  }
}

std::string cell_text(UtcSeconds t, int row, int col, const char* row_name, const char* col_name) {
  return "time " + format_iso8601(t) + ", " + row_name + " " + std::to_string(row) + ", " + col_name +
         " " + std::to_string(col);
}

}  // namespace tideplan
