#include "io/scenario/scenario_keys.hpp"

#include <algorithm>

#include "core/errors.hpp"

namespace tideplan {

Place read_place(const ScenarioFile& f, const std::string& key, bool required) {
  Place p;
  p.key = key;
  const auto lon = f.optional_number(key + ".lon"), lat = f.optional_number(key + ".lat");
  const auto x = f.optional_number(key + ".x_m"), y = f.optional_number(key + ".y_m");
  if (lon.has_value() != lat.has_value()) f.fail(key + (lon ? ".lat" : ".lon"), "a number (lon and lat go together)");
  if (x.has_value() != y.has_value()) f.fail(key + (x ? ".y_m" : ".x_m"), "a number (x_m and y_m go together)");
  if (lon && x) f.fail(key + ".x_m", "nothing: give either lon/lat or x_m/y_m, not both");
  if (lon) {
    if (*lon < -180 || *lon > 360) f.fail(key + ".lon", "a longitude in degrees");
    if (*lat < -90 || *lat > 90) f.fail(key + ".lat", "a latitude in degrees");
    p.geo = GeoPoint{*lon, *lat};
  } else if (x) {
    p.x_m = x;
    p.y_m = y;
  } else if (required) {
    f.fail(key + ".lon", "a position: lon/lat in degrees or x_m/y_m in metres");
  }
  return p;
}

void check_keys(const ScenarioFile& f, const std::string& key, const std::vector<std::string>& known) {
  for (const std::string& k : f.map_keys(key))
    if (std::find(known.begin(), known.end(), k) == known.end()) {
      std::string list;
      for (const auto& a : known) list += (list.empty() ? "" : ", ") + a;
      throw InputError(f.where(key + "." + k) + ": unknown key '" + key + "." + k +
                       "' (expected one of: " + list + ")");
    }
}

const std::string kPlainName =
    "a plain name: letters, digits, '-', '_' and '.', at most 100 characters, not starting with '.'";

bool plain_name(const std::string& name) {
  if (name.empty() || name.size() > 100 || name[0] == '.') return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_' ||
           c == '.';
  });
}

}  // namespace tideplan
