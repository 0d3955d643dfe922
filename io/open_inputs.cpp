#include "io/open_inputs.hpp"

#include <algorithm>
#include <mutex>
#include <vector>

namespace tideplan {
namespace {

std::mutex mutex;
std::vector<std::string> open_files;

}  // namespace

void note_input_opened(const std::filesystem::path& file) {
  std::lock_guard<std::mutex> lock(mutex);
  open_files.push_back(file.string());
}

void note_input_closed(const std::filesystem::path& file) {
  std::lock_guard<std::mutex> lock(mutex);
  const auto it = std::find(open_files.rbegin(), open_files.rend(), file.string());
  if (it != open_files.rend()) open_files.erase(std::next(it).base());
}

std::string input_being_read() {
  std::lock_guard<std::mutex> lock(mutex);
  return open_files.empty() ? "" : open_files.back();
}

}  // namespace tideplan
