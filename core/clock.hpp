#pragma once
// UTC instants as seconds since 1970-01-01T00:00:00Z (double), the one time scale used inside
// tideplan; parsing and formatting of ISO 8601 times and of durations such as "12h".
#include <cstddef>
#include <optional>
#include <string>

namespace tideplan {

using UtcSeconds = double;

// Days from 1970-01-01 in the proleptic Gregorian calendar (Howard Hinnant's algorithm).
long days_from_civil(long year, unsigned month, unsigned day);

// "2018-09-13T23:27:00Z", "2018-09-13 23:27", "2018-09-13T23:27:00+00:00", "2018-09-13".
// A zone offset other than UTC is converted. Returns nullopt when the text is not such a time.
std::optional<UtcSeconds> parse_iso8601(const std::string& text);

// "2018-09-13T23:27Z" (seconds shown only when not zero, or always with `with_seconds`;
// fractions rounded to 1 s).
std::string format_iso8601(UtcSeconds t, bool with_seconds = false);

// "12h", "10min", "90s", "1.5h", "2d", "1h30min". Returns nullopt when malformed or negative,
// +inf for a number beyond a double.
std::optional<double> parse_duration_s(const std::string& text);

// The longest text parse_iso8601 reads as a time; longer is malformed.
inline constexpr std::size_t kMaxTimeText = 64;

// "2h 10min" style for logs and reports.
std::string format_duration(double seconds);

}  // namespace tideplan
