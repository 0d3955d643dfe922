#pragma once
// Write to a temporary name beside the destination, rename when complete: a failed or
// killed run never leaves a partial file under the real name, and the last good one stays.
#include <filesystem>

namespace tideplan {

class AtomicOutput {
 public:
  explicit AtomicOutput(std::filesystem::path destination);
  ~AtomicOutput();  // removes the temporary unless committed
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  const std::filesystem::path& temporary() const { return temporary_; }
  const std::filesystem::path& destination() const { return destination_; }
  void commit();  // rename(2) onto the destination

 private:
  std::filesystem::path destination_, temporary_;
  bool committed_ = false;
};

// Removes the temporaries of every AtomicOutput not yet committed: for a stage ended by a
// signal or its time limit (pipeline/stage/stage_guard.hpp), whose destructors never run.
void remove_unfinished_outputs();

}  // namespace tideplan
