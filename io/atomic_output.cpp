#include "io/atomic_output.hpp"

#include <unistd.h>

#include <cstdio>
#include <system_error>

namespace fs = std::filesystem;

namespace tideplan {

AtomicOutput::AtomicOutput(fs::path destination) : destination_(std::move(destination)) {
  if (!destination_.parent_path().empty()) fs::create_directories(destination_.parent_path());
  // Same folder, so rename is atomic; the pid keeps concurrent writers apart; the name keeps
  // the extension so that libraries choosing a format by it still do.
  temporary_ = destination_.parent_path() /
               (".tmp-" + std::to_string(getpid()) + "-" + destination_.filename().string());
}

AtomicOutput::~AtomicOutput() {
  if (!committed_) {
    std::error_code ec;
    fs::remove(temporary_, ec);
  }
}

void AtomicOutput::commit() {
  fs::rename(temporary_, destination_);
  committed_ = true;
}

}  // namespace tideplan
