#pragma once
// What tideplan-ingest does: open the scenario's forecast files with the layout's reader,
// resolve window.start: low_tide at the tide station, and read only the times the scenario
// needs (the departure window and its arrival margin).
#include "io/artefacts/forecast_artefact.hpp"
#include "io/scenario/scenario.hpp"

namespace tideplan {

ForecastArtefact ingest_forecast(const Scenario& scenario);

}  // namespace tideplan
