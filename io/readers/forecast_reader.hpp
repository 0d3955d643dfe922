#pragma once
// One interface for every model layout (docs/formats.md). A reader opens one file, checks
// and reads the static grid and the times at once, and reads the time-varying fields of a
// run of times on request, so that only the span a scenario needs is read.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "io/readers/model_forecast.hpp"
#include "io/scenario/scenario.hpp"

namespace tideplan {

class ForecastReader {
 public:
  virtual ~ForecastReader() = default;
  virtual const std::filesystem::path& path() const = 0;
  virtual const ModelGrid& grid() const = 0;
  virtual const std::vector<UtcSeconds>& times() const = 0;
  // Times [first, first + count) of this file, appended to `out`. InputError naming the
  // file, variable and place when a wet cell holds no number.
  virtual void read(std::size_t first, std::size_t count, ModelState& out) const = 0;
  // The water level of one cell at every time of the file, for finding the low tide.
  virtual std::vector<float> water_level_series(std::size_t cell) const = 0;
  virtual bool synthetic() const = 0;
};

// The reader of forecast.layout for one file.
std::unique_ptr<ForecastReader> open_forecast_file(const std::filesystem::path& file, const ForecastSpec& spec);

}  // namespace tideplan
