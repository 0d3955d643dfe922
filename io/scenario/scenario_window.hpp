#pragma once
// The scenario's departure window made concrete against a forecast's times.
#include <optional>
#include <vector>

#include "core/departure_window.hpp"
#include "io/scenario/scenario.hpp"

namespace tideplan {

// window.start explicit: as given; first_forecast_time: the forecast's first time; low_tide:
// the start an upstream stage found and recorded (`recorded_start`). InputError when the
// window does not lie within the forecast.
DepartureWindow resolve_window(const Scenario& s, const std::vector<UtcSeconds>& forecast_times,
                               std::optional<UtcSeconds> recorded_start, const std::string& source);

}  // namespace tideplan
