#include "io/readers/forecast_series.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/errors.hpp"

namespace tideplan {
namespace {

constexpr std::size_t kTimesPerRead = 8;
constexpr double kTimeTolerance_s = 1.0;  // times are written rounded to the second

bool same_grid(const ModelGrid& a, const ModelGrid& b) {
  if (a.rows != b.rows || a.cols != b.cols) return false;
  for (std::size_t p = 0; p < a.size(); ++p) {
    const bool both_nan = std::isnan(a.lon_deg[p]) && std::isnan(b.lon_deg[p]);
    if (!both_nan && (std::fabs(a.lon_deg[p] - b.lon_deg[p]) > 1e-7 || std::fabs(a.lat_deg[p] - b.lat_deg[p]) > 1e-7))
      return false;
  }
  return true;
}

}  // namespace

ForecastSeries::ForecastSeries(std::vector<std::unique_ptr<ForecastReader>> files) : files_(std::move(files)) {
  const ModelGrid& g = files_.front()->grid();
  for (const auto& f : files_)
    if (!same_grid(f->grid(), g))
      throw InputError(f->path().string() + ": its grid (" + std::to_string(f->grid().rows) + " x " +
                       std::to_string(f->grid().cols) + " cells) differs from that of " +
                       files_.front()->path().string() + "; files joined along time must share one grid");
  // Newest last: a later file overwrites an earlier one at the times they share.
  std::vector<std::size_t> order(files_.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return files_[a]->times().front() < files_[b]->times().front();
  });
  std::map<UtcSeconds, std::pair<std::size_t, std::size_t>> source;
  for (std::size_t f : order)
    for (std::size_t k = 0; k < files_[f]->times().size(); ++k) source[files_[f]->times()[k]] = {f, k};
  for (const auto& [t, fk] : source) {
    times_.push_back(t);
    file_of_.push_back(fk.first);
    index_in_file_.push_back(fk.second);
  }
}

void ForecastSeries::span_indices(UtcSeconds from, UtcSeconds to, std::size_t& first, std::size_t& last) const {
  first = std::upper_bound(times_.begin(), times_.end(), from + kTimeTolerance_s) - times_.begin();
  first = first == 0 ? 0 : first - 1;
  last = std::lower_bound(times_.begin(), times_.end(), to - kTimeTolerance_s) - times_.begin();
  last = std::min(last, times_.size() - 1);
}

std::size_t ForecastSeries::times_in_span(UtcSeconds from, UtcSeconds to) const {
  std::size_t first, last;
  span_indices(from, to, first, last);
  return last >= first ? last - first + 1 : 0;
}

std::string ForecastSeries::covered_text() const {
  return format_iso8601(times_.front()) + " to " + format_iso8601(times_.back());
}

ModelForecast ForecastSeries::read_span(UtcSeconds from, UtcSeconds to, const std::string& needed_by) const {
  if (from < times_.front() - kTimeTolerance_s || to > times_.back() + kTimeTolerance_s)
    throw InputError(files_.front()->path().string() + (files_.size() > 1 ? " and the other forecast files" : "") +
                     ": the forecast covers " + covered_text() + ", but the scenario needs " +
                     format_iso8601(from) + " to " + format_iso8601(to) + " (" + needed_by + ")");
  std::size_t first, last;
  span_indices(from, to, first, last);
  ModelForecast out;
  out.grid = grid();
  for (const auto& f : files_) {
    out.sources.push_back(f->path().string());
    out.synthetic = out.synthetic || f->synthetic();
  }
  const std::size_t values = (last - first + 1) * out.grid.size();
  out.state.east_mps.reserve(values);
  out.state.north_mps.reserve(values);
  out.state.water_level_m.reserve(values);
  out.state.wet.reserve(values);
  // Runs of consecutive times from one file are read as hyperslabs of a few times each: the
  // readers' input buffers then stay small and warm instead of doubling the memory.
  for (std::size_t k = first; k <= last;) {
    std::size_t run = 1;
    while (run < kTimesPerRead && k + run <= last && file_of_[k + run] == file_of_[k] &&
           index_in_file_[k + run] == index_in_file_[k] + run)
      ++run;
    files_[file_of_[k]]->read(index_in_file_[k], run, out.state);
    for (std::size_t m = 0; m < run; ++m) out.times.push_back(times_[k + m]);
    k += run;
  }
  return out;
}

std::vector<float> ForecastSeries::water_level_series(std::size_t cell) const {
  std::vector<std::vector<float>> per_file(files_.size());
  std::vector<float> out(times_.size());
  for (std::size_t k = 0; k < times_.size(); ++k) {
    auto& series = per_file[file_of_[k]];
    if (series.empty()) series = files_[file_of_[k]]->water_level_series(cell);
    out[k] = series[index_in_file_[k]];
  }
  return out;
}

}  // namespace tideplan
