// libFuzzer target: a model reader (io/readers/forecast_reader.hpp) on any bytes as a NetCDF file,
// its layout chosen at build time (TIDEPLAN_FUZZ_LAYOUT: delft3d, roms or cf). It reads what
// ingest reads: the static grid and times, then every time step when they fit the memory
// bound ingest would check first. A refusal is an InputError.
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "core/errors.hpp"
#include "io/readers/forecast_reader.hpp"

namespace fs = std::filesystem;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const fs::path file = fs::temp_directory_path() / ("tideplan-fuzz-" + std::to_string(getpid())) / "map.nc";
  fs::create_directories(file.parent_path());
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  tideplan::ForecastSpec spec;
  spec.layout = TIDEPLAN_FUZZ_LAYOUT;
  spec.current_layer = "surface";
  try {
    const auto reader = tideplan::open_forecast_file(file, spec);
    const double values = double(reader->grid().size()) * double(reader->times().size());
    if (values * tideplan::ModelState::kBytesPerValue < 256e6) {  // ingest refuses more (solver.max_memory_gib)
      tideplan::ModelState state;
      reader->read(0, reader->times().size(), state);
    }
  } catch (const tideplan::InputError&) {
  } catch (const std::runtime_error&) {  // the stages exit 1 with it: a failure, not a crash
  }
  return 0;
}
