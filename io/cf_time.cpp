#include "io/cf_time.hpp"

#include <algorithm>
#include <regex>

#include "core/errors.hpp"
#include "io/netcdf_file.hpp"

namespace tideplan {

CfTimeUnits parse_cf_time_units(const std::string& units, const std::string& calendar,
                                const std::string& context) {
  std::string cal = calendar;
  std::transform(cal.begin(), cal.end(), cal.begin(), ::tolower);
  if (!cal.empty() && cal != "standard" && cal != "gregorian" && cal != "proleptic_gregorian")
    throw InputError(context + ": calendar '" + calendar +
                     "' is not supported (expected standard, gregorian or proleptic_gregorian)");
  static const std::regex re(R"(^\s*(seconds?|secs?|s|minutes?|mins?|hours?|hrs?|h|days?|d)\s+since\s+(.+?)\s*$)",
                             std::regex::icase);
  std::smatch m;
  // A CF units string is short; std::regex recurses once per character of a long one.
  if (units.size() > 256 || !std::regex_match(units, m, re))
    throw InputError(context + ": time units '" + units +
                     "' not understood (expected '<seconds|minutes|hours|days> since <date>')");
  std::string unit = m[1];
  std::transform(unit.begin(), unit.end(), unit.begin(), ::tolower);
  CfTimeUnits out;
  out.seconds_per_unit = unit[0] == 's' ? 1 : unit[0] == 'm' ? 60 : unit[0] == 'h' ? 3600 : 86400;
  std::string date = m[2];
  // CF allows "1970-1-1 0:0:0" and a trailing zone; normalise single-digit fields.
  static const std::regex loose(R"(^(\d{1,4})-(\d{1,2})-(\d{1,2})(?:[ T](\d{1,2}):(\d{1,2})(?::(\d{1,2}(?:\.\d*)?))?)?\s*(.*)$)");
  std::smatch d;
  if (std::regex_match(date, d, loose)) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d", std::stoi(d[1]), std::stoi(d[2]),
                  std::stoi(d[3]), d[4].matched ? std::stoi(d[4]) : 0, d[5].matched ? std::stoi(d[5]) : 0,
                  d[6].matched ? static_cast<int>(std::stod(d[6])) : 0);
    const std::string zone = d[7];
    const bool utc = zone == "UTC" || zone == "utc" || zone == "GMT";
    date = std::string(buf) + (utc ? std::string("Z") : zone);
  }
  const auto epoch = parse_iso8601(date);
  if (!epoch) throw InputError(context + ": reference date in time units '" + units + "' not understood");
  out.epoch = *epoch;
  return out;
}

std::vector<UtcSeconds> read_cf_times(const NcFile& file, const std::string& variable) {
  const std::string context = file.path().string() + ": variable '" + variable + "'";
  const auto units = file.text_att(variable, "units");
  if (!units) throw InputError(context + ": missing 'units' attribute (expected '<unit> since <date>')");
  const CfTimeUnits u = parse_cf_time_units(*units, file.text_att(variable, "calendar").value_or(""), context);
  std::vector<double> raw = file.read_doubles(variable);
  for (double& t : raw) t = u.epoch + t * u.seconds_per_unit;
  return raw;
}

}  // namespace tideplan
