#pragma once
// Several forecast files joined along time, and only the span a scenario needs read.
#include <memory>
#include <vector>

#include "io/readers/forecast_reader.hpp"
#include "io/readers/model_forecast.hpp"

namespace tideplan {

class ForecastSeries {
 public:
  // All files must share one grid (InputError naming the first that differs).
  explicit ForecastSeries(std::vector<std::unique_ptr<ForecastReader>> files);

  const ModelGrid& grid() const { return files_.front()->grid(); }
  // The joined times: where files overlap, the newest file (the latest first time; of equal
  // first times, the later name) provides the time.
  const std::vector<UtcSeconds>& times() const { return times_; }
  std::string covered_text() const;  // "2018-09-10T00:00Z to 2018-09-22T00:00Z"

  // The forecast from the last time at or before `from` to the first at or after `to`.
  // InputError when the files do not cover [from, to], saying which span they cover;
  // `needed_by` names the scenario keys behind the span.
  ModelForecast read_span(UtcSeconds from, UtcSeconds to, const std::string& needed_by) const;
  // How many forecast times read_span(from, to) reads: the samples covering [from, to].
  std::size_t times_in_span(UtcSeconds from, UtcSeconds to) const;
  // The water level of one cell over the joined times (NaN where that cell is dry or has none).
  std::vector<float> water_level_series(std::size_t cell) const;

 private:
  void span_indices(UtcSeconds from, UtcSeconds to, std::size_t& first, std::size_t& last) const;

  std::vector<std::unique_ptr<ForecastReader>> files_;
  std::vector<UtcSeconds> times_;
  std::vector<std::size_t> file_of_, index_in_file_;  // per joined time
};

}  // namespace tideplan
