#include "io/gdal_errors.hpp"

#include <cpl_error.h>

#include <mutex>

#include "io/log.hpp"

namespace tideplan {
namespace {

std::mutex mutex;
std::string first_failure;

void CPL_STDCALL keep_first(CPLErr level, CPLErrorNum number, const char* message) {
  const std::string text = message ? std::string(message).substr(0, 300) : "";
  if (level == CE_Failure || level == CE_Fatal) {
    std::lock_guard<std::mutex> lock(mutex);
    if (first_failure.empty()) first_failure = text.empty() ? "error " + std::to_string(number) : text;
    return;
  }
  if (level == CE_Warning) Log::debug("GDAL: " + text);
}

}  // namespace

void install_gdal_error_handler() { CPLSetErrorHandler(keep_first); }

std::string take_gdal_error() {
  std::lock_guard<std::mutex> lock(mutex);
  std::string out;
  out.swap(first_failure);
  return out;
}

}  // namespace tideplan
