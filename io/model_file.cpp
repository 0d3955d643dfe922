#include "io/model_file.hpp"

#include <algorithm>

#include "core/errors.hpp"
#include "io/cf_time.hpp"
#include "io/scenario.hpp"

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
              "); models on projected coordinates are not supported");
}

std::string cell_text(UtcSeconds t, int row, int col, const char* row_name, const char* col_name) {
  return "time " + format_iso8601(t) + ", " + row_name + " " + std::to_string(row) + ", " + col_name +
         " " + std::to_string(col);
}

}  // namespace tideplan
