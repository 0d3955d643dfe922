#include "io/atomic_output.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <mutex>
#include <system_error>
#include <vector>

namespace fs = std::filesystem;

namespace tideplan {
namespace {

std::mutex mutex;
std::vector<fs::path> unfinished;

void forget(const fs::path& temporary) {
  std::lock_guard<std::mutex> lock(mutex);
  const auto it = std::find(unfinished.begin(), unfinished.end(), temporary);
  if (it != unfinished.end()) unfinished.erase(it);
}

}  // namespace

void remove_unfinished_outputs() {
  std::lock_guard<std::mutex> lock(mutex);
  // Every file of this process's prefix beside them: libraries add their own beside a
  // temporary (SQLite's .tmp-PID-tideplan.gpkg-journal).
  const std::string prefix = ".tmp-" + std::to_string(getpid()) + "-";
  for (const fs::path& t : unfinished) {
    std::error_code ec, removed;
    const fs::path dir = t.parent_path().empty() ? fs::path(".") : t.parent_path();
    for (auto it = fs::directory_iterator(dir, ec); !ec && it != fs::directory_iterator(); it.increment(ec))
      if (it->path().filename().string().rfind(prefix, 0) == 0) fs::remove(it->path(), removed);
  }
  unfinished.clear();
}

AtomicOutput::AtomicOutput(fs::path destination) : destination_(std::move(destination)) {
  if (!destination_.parent_path().empty()) fs::create_directories(destination_.parent_path());
  // Same folder, so rename is atomic; the pid keeps concurrent writers apart; the name keeps
  // the extension so that libraries choosing a format by it still do.
  temporary_ = destination_.parent_path() /
               (".tmp-" + std::to_string(getpid()) + "-" + destination_.filename().string());
  std::lock_guard<std::mutex> lock(mutex);
  unfinished.push_back(temporary_);
}

AtomicOutput::~AtomicOutput() {
  if (!committed_) {
    std::error_code ec;
    fs::remove(temporary_, ec);
  }
  forget(temporary_);
}

void AtomicOutput::commit() {
  fs::rename(temporary_, destination_);
  committed_ = true;
  forget(temporary_);
}

}  // namespace tideplan
