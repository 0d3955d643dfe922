#pragma once
// What the scenario asks the derive stage for, in the plane of value.nc: places projected,
// the candidate area rasterized, and every time, place and speed checked against value.nc.
#include <optional>

#include "core/flow/flow_field.hpp"
#include "core/products/derived_products.hpp"
#include "io/artefacts/value_artefact.hpp"
#include "io/scenario/scenario.hpp"

namespace tideplan {

// InputError naming the scenario key when a departure lies outside the window, a place
// outside the grid, a speed has no value function or no allowed interval meets the window.
DeriveRequest derive_request(const Scenario& s, const ValueArtefact& values);

// The scenario's mission (none without a `mission:` section), checked as the solve stage
// checked it (io/stages/mission_in_water.hpp), and against value.nc: InputError when value.nc
// has no mission stages, or not one per stop, or the launch lies outside the grid.
std::optional<MissionRequest> mission_request(const Scenario& s, const ValueArtefact& values, const FlowField& flow);

}  // namespace tideplan
