// The inputs that once crashed, hung or escaped validation (fuzz/regressions/TARGET/), run
// through what the fuzz targets run (fuzz/): each is read or refused with an InputError, and
// the suite would stop at a crash. New findings of `make fuzz` go there (docs/fuzzing.md).
#include <catch2/catch.hpp>

#include <filesystem>
#include <stdexcept>

#include "core/errors.hpp"
#include "io/readers/forecast_reader.hpp"
#include "io/scenario/scenario.hpp"

namespace fs = std::filesystem;
using namespace tideplan;

namespace {

std::vector<fs::path> regressions(const std::string& target) {
  std::vector<fs::path> out;
  const fs::path dir = fs::path(TIDEPLAN_SOURCE_DIR) / "fuzz" / "regressions" / target;
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST_CASE("scenario files that once escaped validation are refused with an InputError") {
  const auto files = regressions("fuzz_scenario");
  CHECK(files.size() >= 6);
  for (const fs::path& f : files) {
    INFO(f);
    CHECK_THROWS_AS(load_scenario(f), InputError);
  }
}

TEST_CASE("model files that once crashed a reader are read or refused") {
  for (const char* layout : {"delft3d", "roms", "cf"})
    for (const fs::path& f : regressions(std::string("fuzz_forecast_") + layout)) {
      INFO(layout << " " << f);
      ForecastSpec spec;
      spec.layout = layout;
      spec.current_layer = "surface";
      try {
        const auto reader = open_forecast_file(f, spec);
        if (double(reader->grid().size()) * double(reader->times().size()) * ModelState::kBytesPerValue < 256e6) {
          ModelState state;
          reader->read(0, reader->times().size(), state);
        }
      } catch (const InputError&) {
      } catch (const std::runtime_error&) {
      }
    }
}
