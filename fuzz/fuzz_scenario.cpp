// libFuzzer target: the scenario loader (io/scenario/scenario.cpp) on any bytes. A refusal is an
// InputError; anything else that escapes (a crash, a sanitizer report, another exception) is
// a finding.
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/errors.hpp"
#include "io/scenario/scenario.hpp"

namespace fs = std::filesystem;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // The loader reads a file by name, as the stages do; its folder gives relative paths.
  static const fs::path file = fs::temp_directory_path() / ("tideplan-fuzz-" + std::to_string(getpid())) / "s.yaml";
  fs::create_directories(file.parent_path());
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    const tideplan::Scenario s = tideplan::load_scenario(file);
    (void)s.speeds();
  } catch (const tideplan::InputError&) {
  }
  return 0;
}
