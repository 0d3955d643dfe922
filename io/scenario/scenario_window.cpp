#include "io/scenario/scenario_window.hpp"

#include "core/errors.hpp"

namespace tideplan {

DepartureWindow resolve_window(const Scenario& s, const std::vector<UtcSeconds>& times,
                               std::optional<UtcSeconds> recorded_start, const std::string& source) {
  UtcSeconds start = 0;
  switch (s.window.start_kind) {
    case WindowSpec::Start::explicit_time: start = s.window.start; break;
    case WindowSpec::Start::first_forecast_time: start = times.front(); break;
    case WindowSpec::Start::low_tide:
      if (!recorded_start)
        throw InputError(source + ": window.start is low_tide but no 'window_start' attribute was "
                         "recorded (run tideplan-ingest and tideplan-regrid first)");
      start = *recorded_start;
      break;
  }
  const DepartureWindow w = DepartureWindow::from_duration(start, s.window.duration_s,
                                                           s.window.departure_step_s, s.window.arrival_margin_s);
  if (times.size() > 1 && (w.start < times.front() - 1 || w.horizon_end > times.back() + 1))
    throw InputError(source + ": the departure window " + format_iso8601(w.start) + " to " +
                     format_iso8601(w.horizon_end) + " (window.start, window.duration, "
                     "window.arrival_margin) is outside the forecast, which covers " +
                     format_iso8601(times.front()) + " to " + format_iso8601(times.back()));
  return w;
}

}  // namespace tideplan
