#pragma once
// How the stages handle travel depths (vehicle.depths_m; docs/depth.md): each depth is the
// scenario's chain with the current at that depth (forecast.current_layer) and water shallower
// than the depth plus vehicle.bottom_clearance_m as an obstacle, its artefacts in a folder of
// its own, depth-<d>m/{forecast,flow,value,fixed_value}.nc beside the scenario's own.
#include <filesystem>
#include <string>

#include "io/scenario/scenario.hpp"

namespace tideplan {

// "2m", "12.5m": the depth's folder suffix and its label in maps and logs.
std::string travel_depth_label(double depth_m);
// <work_dir>/depth-<d>m/<file>, for depth k of s.vehicle.depth.
std::filesystem::path travel_depth_artefact(const Scenario& s, std::size_t k, const std::string& file);
// The value function of a vehicle holding depth k from start to arrival (no depth change):
// what the choice of depth is compared with.
inline constexpr const char* kFixedDepthValue = "fixed_value.nc";
// The scenario as seen at depth k: forecast.current_layer that depth, vehicle.min_depth_m the
// water it needs (at least the scenario's own).
Scenario scenario_at_travel_depth(const Scenario& s, std::size_t k);

}  // namespace tideplan
