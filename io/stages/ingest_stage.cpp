#include "io/stages/ingest_stage.hpp"

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <limits>

#include "core/errors.hpp"
#include "core/flow/low_water.hpp"
#include "io/readers/forecast_files.hpp"
#include "io/readers/forecast_series.hpp"
#include "io/log.hpp"
#include "io/geo/projection.hpp"

namespace tideplan {
namespace {

// A semi-diurnal tide has a low water within any 12 h 25 min; 13 h leaves room.
constexpr double kLowWaterSearch_s = 13 * 3600.0;

// The model cell nearest the tide station, among cells of the model domain.
std::size_t station_cell(const ModelGrid& g, const GeoPoint& station, double& distance_m) {
  const Projection local(Projection::utm_zone_for(station.lon_deg, station.lat_deg));
  double sx, sy;
  local.to_plane(station.lon_deg, station.lat_deg, sx, sy);
  std::vector<double> x(g.lon_deg), y(g.lat_deg);
  for (std::size_t p = 0; p < g.size(); ++p)
    if (!g.in_domain[p]) x[p] = y[p] = 0;  // placeholders, skipped below
  local.to_plane(x, y);
  std::size_t best = g.size();
  distance_m = std::numeric_limits<double>::infinity();
  for (std::size_t p = 0; p < g.size(); ++p) {
    if (!g.in_domain[p]) continue;
    const double d = std::hypot(x[p] - sx, y[p] - sy);
    if (d < distance_m) distance_m = d, best = p;
  }
  if (best == g.size()) throw InputError("forecast.path: the model has no active cell (nothing to ingest)");
  return best;
}

UtcSeconds low_tide_start(const Scenario& s, const ForecastSeries& series) {
  const WindowSpec& w = s.window;
  double distance_m = 0;
  const std::size_t cell = station_cell(series.grid(), *w.tide_station, distance_m);
  const int row = static_cast<int>(cell / series.grid().cols), col = static_cast<int>(cell % series.grid().cols);
  char where[160];
  std::snprintf(where, sizeof where, "tide station (%.5f, %.5f) -> model cell row %d, col %d, %.0f m away",
                w.tide_station->lon_deg, w.tide_station->lat_deg, row, col, distance_m);
  if (distance_m > 5000)
    throw InputError(s.file.string() + ": key 'window.tide_station': the nearest model cell is " +
                     std::to_string(static_cast<int>(distance_m)) + " m away (expected a station inside the model)");
  const std::vector<UtcSeconds>& t = series.times();
  const UtcSeconds end = w.low_tide_after + kLowWaterSearch_s;
  if (w.low_tide_after < t.front() || w.low_tide_after >= t.back())
    throw InputError(s.file.string() + ": key 'window.low_tide_after': " + format_iso8601(w.low_tide_after) +
                     " is outside the forecast, which covers " + series.covered_text());
  const auto low = first_low_water(t, series.water_level_series(cell), w.low_tide_after);
  if (!low || low->time > end)
    throw InputError(s.file.string() + ": key 'window.start': no low water at the " + std::string(where) +
                     " between " + format_iso8601(w.low_tide_after) + " and " +
                     format_iso8601(std::min(end, t.back())) + " (the forecast covers " + series.covered_text() + ")");
  char msg[400];
  std::snprintf(msg, sizeof msg,
                "window.start: low_tide: first low water after %s at the %s: %s, level %.3f m "
                "(parabola through the samples at %s, %s, %s)",
                format_iso8601(w.low_tide_after).c_str(), where, format_iso8601(low->time).c_str(), low->level_m,
                format_iso8601(t[low->sample - 1]).c_str(), format_iso8601(t[low->sample]).c_str(),
                format_iso8601(t[low->sample + 1]).c_str());
  Log::info(msg);
  return low->time;
}

}  // namespace

ForecastArtefact ingest_forecast(const Scenario& s) {
  std::vector<std::unique_ptr<ForecastReader>> files;
  for (const auto& path : expand_forecast_path(s.forecast.path)) files.push_back(open_forecast_file(path, s.forecast));
  const std::size_t count = files.size();
  const ForecastSeries series(std::move(files));
  Log::info(std::to_string(count) + " " + s.forecast.layout + " file(s), " + std::to_string(series.grid().rows) +
            " x " + std::to_string(series.grid().cols) + " cells, " + std::to_string(series.times().size()) +
            " times covering " + series.covered_text());
  ForecastArtefact a;
  UtcSeconds start = 0;
  std::string keys = "window.start, window.duration, window.arrival_margin";
  switch (s.window.start_kind) {
    case WindowSpec::Start::explicit_time: start = s.window.start; break;
    case WindowSpec::Start::first_forecast_time: start = series.times().front(); break;
    case WindowSpec::Start::low_tide:
      start = low_tide_start(s, series);
      a.window_start = start;
      keys = "the low water found after window.low_tide_after, window.duration, window.arrival_margin";
      break;
  }
  const UtcSeconds end = start + s.window.duration_s + s.window.arrival_margin_s;
  // Refused before reading, like a solver grid too big: the span is held whole in memory.
  const std::size_t times = series.times_in_span(start, end);
  s.check_memory(double(times) * double(series.grid().size()) * ModelState::kBytesPerValue,
                 s.forecast.path + ": the span of " + std::to_string(times) + " forecast times of " +
                     std::to_string(series.grid().rows) + " x " + std::to_string(series.grid().cols) + " model cells",
                 "shorten window.duration or window.arrival_margin");
  a.forecast = series.read_span(start, end, keys);
  a.forecast.layout = s.forecast.layout;
  Log::info("read " + std::to_string(a.forecast.times.size()) + " times, " + format_iso8601(a.forecast.times.front()) +
            " to " + format_iso8601(a.forecast.times.back()) + (a.forecast.synthetic ? " (synthetic forecast)" : ""));
  return a;
}

}  // namespace tideplan
