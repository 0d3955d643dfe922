#include "io/log.hpp"

#include <unistd.h>

#include <cstdio>
#include <ctime>
#include <mutex>

#include "core/clock.hpp"

namespace tideplan {
namespace {
std::string g_stage = "tideplan";
LogLevel g_level = LogLevel::info;
std::mutex g_mutex;

const char* level_name(LogLevel l) {
  switch (l) {
    case LogLevel::debug: return "DEBUG";
    case LogLevel::info: return "INFO ";
    case LogLevel::warn: return "WARN ";
    case LogLevel::error: return "ERROR";
  }
  return "?";
}
// A record is one line of at most kMaxRecord characters, whatever it quotes: values from a
// scenario or a NetCDF attribute may hold newlines or run to 100 KB.
constexpr std::size_t kMaxRecord = 1000;

std::string one_line(const std::string& message) { return printable(message, kMaxRecord); }
}  // namespace

std::string printable(const std::string& text, std::size_t max_chars) {
  std::string out;
  std::size_t used = 0;
  for (; used < text.size() && out.size() < max_chars; ++used) {
    const char c = text[used];
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", static_cast<unsigned char>(c));
      out += hex;
    } else {
      out += c;
    }
  }
  if (used < text.size()) out += "... (" + std::to_string(text.size()) + " characters)";
  return out;
}

void Log::set_stage(const std::string& stage) { g_stage = stage; }
void Log::set_level(LogLevel level) { g_level = level; }
LogLevel Log::level() { return g_level; }
bool Log::stderr_is_terminal() { return isatty(STDERR_FILENO) == 1; }

void Log::write(LogLevel level, const std::string& message) {
  if (level < g_level) return;
  std::lock_guard<std::mutex> lock(g_mutex);
  const std::string stamp = format_iso8601(static_cast<double>(std::time(nullptr)), true);
  std::fprintf(stderr, "%s %s %s: %s\n", stamp.c_str(), level_name(level), g_stage.c_str(),
               one_line(message).c_str());
  std::fflush(stderr);
}

Progress::Progress(std::string what)
    : what_(std::move(what)), terminal_(Log::stderr_is_terminal()),
      start_(std::chrono::steady_clock::now()) {}

Progress::~Progress() { finish(); }

void Progress::update(double fraction) {
  if (done_) return;
  fraction = fraction < 0 ? 0 : fraction > 1 ? 1 : fraction;
  if (terminal_) {
    const int width = static_cast<int>(fraction * 40);
    if (width == last_width_) return;
    last_width_ = width;
    std::lock_guard<std::mutex> lock(g_mutex);
    std::fprintf(stderr, "\r%s [%-40s] %3d%%", what_.c_str(), std::string(width, '#').c_str(),
                 static_cast<int>(fraction * 100));
    std::fflush(stderr);
  } else {
    const int decile = static_cast<int>(fraction * 10);
    if (decile == last_decile_) return;
    last_decile_ = decile;
    if (decile > 0 && decile < 10) Log::info(what_ + ": " + std::to_string(decile * 10) + " %");
  }
}

void Progress::finish() {
  if (done_) return;
  done_ = true;
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (terminal_ && last_width_ >= 0) {
    std::lock_guard<std::mutex> lock(g_mutex);
    std::fprintf(stderr, "\r%*s\r", static_cast<int>(what_.size()) + 48, "");
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, ": done in %.2f s", s);
  Log::info(what_ + buf);
}

}  // namespace tideplan
