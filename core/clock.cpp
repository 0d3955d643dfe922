#include "core/clock.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <regex>

namespace tideplan {

long days_from_civil(long y, unsigned m, unsigned d) {
  y -= m <= 2;
  const long era = (y >= 0 ? y : y - 399) / 400;
  const unsigned yoe = static_cast<unsigned>(y - era * 400);
  const unsigned doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + static_cast<long>(doe) - 719468;
}

static void civil_from_days(long z, long& y, unsigned& m, unsigned& d) {
  z += 719468;
  const long era = (z >= 0 ? z : z - 146096) / 146097;
  const unsigned doe = static_cast<unsigned>(z - era * 146097);
  const unsigned yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  y = static_cast<long>(yoe) + era * 400;
  const unsigned doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const unsigned mp = (5 * doy + 2) / 153;
  d = doy - (153 * mp + 2) / 5 + 1;
  m = mp < 10 ? mp + 3 : mp - 9;
  y += m <= 2;
}

std::optional<UtcSeconds> parse_iso8601(const std::string& text) {
  // libstdc++'s std::regex recurses once per character matched: a 200 kB value overflowed the
  // stack. No time in any format here is longer than this.
  if (text.size() > kMaxTimeText) return std::nullopt;
  static const std::regex re(
      R"(^\s*(\d{4})-(\d{2})-(\d{2})(?:[T ](\d{2}):(\d{2})(?::(\d{2}(?:\.\d+)?))?)?\s*(Z|[+-]\d{2}:?\d{2}|UTC)?\s*$)");
  std::smatch m;
  if (!std::regex_match(text, m, re)) return std::nullopt;
  const long year = std::stol(m[1]);
  const unsigned month = std::stoul(m[2]), day = std::stoul(m[3]);
  const int hour = m[4].matched ? std::stoi(m[4]) : 0;
  const int minute = m[5].matched ? std::stoi(m[5]) : 0;
  const double second = m[6].matched ? std::stod(m[6]) : 0.0;
  if (month < 1 || month > 12 || day < 1 || day > 31 || hour > 23 || minute > 59 || second >= 61)
    return std::nullopt;
  double offset_s = 0;
  if (m[7].matched && m[7] != "Z" && m[7] != "UTC") {
    std::string z = m[7];
    z.erase(std::remove(z.begin(), z.end(), ':'), z.end());
    const int sign = z[0] == '-' ? -1 : 1;
    offset_s = sign * (std::stoi(z.substr(1, 2)) * 3600.0 + std::stoi(z.substr(3, 2)) * 60.0);
  }
  return days_from_civil(year, month, day) * 86400.0 + hour * 3600.0 + minute * 60.0 + second -
         offset_s;
}

std::string format_iso8601(UtcSeconds t, bool with_seconds) {
  const double rounded = std::round(t);
  const long days = static_cast<long>(std::floor(rounded / 86400.0));
  long secs = static_cast<long>(rounded - days * 86400.0);
  long y;
  unsigned mo, d;
  civil_from_days(days, y, mo, d);
  const long h = secs / 3600, mi = (secs % 3600) / 60, s = secs % 60;
  char buf[96];  // room for any long, which keeps -Wformat-truncation quiet
  if (s == 0 && !with_seconds)
    std::snprintf(buf, sizeof buf, "%04ld-%02u-%02uT%02ld:%02ldZ", y, mo, d, h, mi);
  else
    std::snprintf(buf, sizeof buf, "%04ld-%02u-%02uT%02ld:%02ld:%02ldZ", y, mo, d, h, mi, s);
  return buf;
}

std::optional<double> parse_duration_s(const std::string& text) {
  // Parts such as "12h", "1.5 d", "10min 30s", scanned by hand in one pass: std::regex
  // backtracks over every start of a long digit run (a 7.5 kB duration in a scenario took 1 s
  // to refuse, 18 s under ASan) and recurses once per character.
  const std::size_t n = text.size();
  auto digit = [&](std::size_t k) { return k < n && text[k] >= '0' && text[k] <= '9'; };
  auto space = [&](std::size_t k) { return k < n && std::isspace(static_cast<unsigned char>(text[k])); };
  double total = 0;
  std::size_t k = 0;
  while (space(k)) ++k;
  if (k == n) return std::nullopt;
  while (k < n) {
    const std::size_t start = k;
    if (!digit(k)) return std::nullopt;
    while (digit(k)) ++k;
    if (k < n && text[k] == '.' && digit(k + 1)) {
      ++k;
      while (digit(k)) ++k;
    }
    const double value = std::strtod(text.substr(start, k - start).c_str(), nullptr);  // inf beyond a double
    while (space(k)) ++k;
    double unit = 0;
    if (text.compare(k, 3, "min") == 0) unit = 60, k += 3;
    else if (k < n && text[k] == 'd') unit = 86400, ++k;
    else if (k < n && text[k] == 'h') unit = 3600, ++k;
    else if (k < n && text[k] == 's') unit = 1, ++k;
    else return std::nullopt;
    total += value * unit;
    while (space(k)) ++k;
  }
  return total;
}

std::string format_duration(double seconds) {
  const long s = std::lround(std::fabs(seconds));
  char buf[48];
  if (s >= 3600) {
    // To the nearest minute, halves up, as the report and its figures write it (2 h 5 min 52 s:
    // "2h 06min"); from the seconds themselves, not from whole seconds rounded first.
    const long minutes = std::lround(std::fabs(seconds) / 60);
    std::snprintf(buf, sizeof buf, "%s%ldh %02ldmin", seconds < 0 ? "-" : "", minutes / 60, minutes % 60);
  } else if (s >= 60)
    std::snprintf(buf, sizeof buf, "%s%ldmin %02lds", seconds < 0 ? "-" : "", s / 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%s%lds", seconds < 0 ? "-" : "", s);
  return buf;
}

}  // namespace tideplan
