#pragma once
// One-line log records on stderr: "2026-12-13T18:40:02Z INFO  solve: message". A progress
// bar redraws in place only when stderr is a terminal; otherwise (cron) it logs a plain
// line every 10 %.
#include <chrono>
#include <cstddef>
#include <string>

namespace tideplan {

enum class LogLevel { debug, info, warn, error };

// Text from a file as a message may show it: on one line (control characters as \xNN) and at
// most about `max_chars` long, then "... (N characters)". Scenario values and NetCDF
// attributes may hold newlines or run to 100 KB.
std::string printable(const std::string& text, std::size_t max_chars);

class Log {
 public:
  static void set_stage(const std::string& stage);
  static void set_level(LogLevel level);
  static LogLevel level();
  static void write(LogLevel level, const std::string& message);
  static void info(const std::string& m) { write(LogLevel::info, m); }
  static void warn(const std::string& m) { write(LogLevel::warn, m); }
  static void error(const std::string& m) { write(LogLevel::error, m); }
  static void debug(const std::string& m) { write(LogLevel::debug, m); }
  static bool stderr_is_terminal();
};

class Progress {
 public:
  explicit Progress(std::string what);
  ~Progress();
  void update(double fraction);  // 0..1; cheap to call often
  void finish();

 private:
  std::string what_;
  bool terminal_;
  int last_decile_ = -1;
  int last_width_ = -1;
  bool done_ = false;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace tideplan
