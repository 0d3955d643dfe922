#pragma once
// What tideplan-regrid does: the forecast on the model grid (forecast.nc) to the solver's
// Cartesian space-time grid (flow.nc), with every obstacle the scenario asks for.
#include "core/flow/flow_field.hpp"
#include "io/artefacts/forecast_artefact.hpp"
#include "io/scenario/scenario.hpp"

namespace tideplan {

// InputError when the operational area does not overlap the model.
FlowField regrid_forecast(const Scenario& scenario, const ModelForecast& forecast);

}  // namespace tideplan
