#pragma once
// A scenario file merged over configs/defaults.yaml, with strict validation: a key the
// defaults do not list is an error, and every error names the file, line and key path.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/clock.hpp"

namespace tideplan {

// A value as an error message shows it: in single quotes, on one line (control characters as
// \xNN), at most 60 characters of it.
std::string shown_value(const std::string& value);
// True when the text holds a control character (newline, tab, escape, ...).
bool has_control_character(const std::string& text);

// parse_iso8601, refusing a day its month does not have (2018-02-31) instead of rolling it
// into the next month.
std::optional<UtcSeconds> parse_calendar_time(const std::string& text);

// The longest duration a scenario may give (3650 days): beyond it a value is a typo.
inline constexpr double kMaxDurationS = 3650 * 86400.0;

class ScenarioFile {
 public:
  // Reads the defaults and the scenario; throws InputError on malformed YAML or unknown keys.
  static ScenarioFile load(const std::filesystem::path& scenario,
                           const std::filesystem::path& defaults);
  // The defaults shipped with tideplan (TIDEPLAN_DEFAULTS overrides the location).
  static std::filesystem::path default_defaults_path();

  const std::filesystem::path& path() const { return scenario_path_; }
  const YAML::Node& merged() const { return merged_; }

  // Key paths are "vehicle.speed_mps" or "rendezvous[1].vehicles[0].speed_mps".
  YAML::Node node(const std::string& key) const;
  bool is_null(const std::string& key) const;
  // "scenarios/sado.yaml:12" where the key was set, or the defaults' line.
  std::string where(const std::string& key) const;
  [[noreturn]] void fail(const std::string& key, const std::string& expected) const;

  std::string text(const std::string& key) const;
  std::string choice(const std::string& key, const std::vector<std::string>& allowed) const;
  double number(const std::string& key) const;
  double positive(const std::string& key) const;     // > 0
  // > 0 and at most `at_most` `unit`: beyond it a value is a typo (km for m), not a plan.
  double positive_at_most(const std::string& key, double at_most, const std::string& unit) const;
  double non_negative(const std::string& key) const;  // >= 0
  std::optional<double> optional_number(const std::string& key) const;  // null -> nullopt
  int integer(const std::string& key) const;
  bool flag(const std::string& key) const;
  double duration_s(const std::string& key) const;  // "12h", "10min", "90s"; at most kMaxDurationS
  UtcSeconds time(const std::string& key) const;    // ISO 8601 UTC, parse_calendar_time
  // A path as written: any text without control characters (a newline in a path would break
  // the stages' one-path-a-line --print-io and every log record).
  std::string path_text(const std::string& key) const;
  // A path in the file, relative to the scenario file's folder unless absolute; "" stays "".
  std::filesystem::path file_path(const std::string& key) const;
  std::size_t list_size(const std::string& key) const;  // a YAML sequence
  std::vector<std::string> text_list(const std::string& key) const;
  std::vector<std::string> map_keys(const std::string& key) const;

 private:
  std::filesystem::path scenario_path_, defaults_path_;
  YAML::Node scenario_, defaults_, merged_;
};

}  // namespace tideplan
