#pragma once
// What the scenario asks the derive stage for, in the plane of value.nc: places projected,
// the candidate area rasterized, and every time, place and speed checked against value.nc.
#include "core/products/derived_products.hpp"
#include "io/artefacts/value_artefact.hpp"
#include "io/scenario/scenario.hpp"

namespace tideplan {

// InputError naming the scenario key when a departure lies outside the window, a place
// outside the grid, a speed has no value function or no allowed interval meets the window.
DeriveRequest derive_request(const Scenario& s, const ValueArtefact& values);

}  // namespace tideplan
