#pragma once
// One forecast time from the model grid to the solver's grid: currents interpolated over wet
// model cells only, rotated to the projected axes, and the cells the vehicle cannot use.
#include <cstdint>
#include <vector>

#include "core/grid/curvilinear_interpolation.hpp"

namespace tideplan {

struct RegridRules {
  bool model_land = true;     // dry or land model cells are obstacles
  bool outside_model = true;  // nodes outside the model grid are obstacles
  double min_depth_m = 0;     // water shallower than this (bed depth + water level) is an obstacle
};

struct RegridPlan {
  PlaneGrid grid;
  const CurvilinearInterpolation* interpolation = nullptr;
  // Per node, cosine and sine of the angle (counter-clockwise) from the projected x axis to
  // true east: an east/north vector is rotated by +this angle to get x/y components.
  std::vector<float> east_cos, east_sin;
  // Obstacles at every time (polygons, outside the area or the model) as a water clearance
  // (core/flow/water_clearance.hpp); empty: none.
  std::vector<float> fixed_clearance;
  RegridRules rules;
};

// Model fields of one time (model cells; `level` and `bed_depth` may be null) to node
// currents u, v (m/s along x, y), the water clearance and the obstacle flags it implies.
// With model_land, the model's shoreline runs along the edges of its dry cells (a single
// dry cell included); with min_depth_m, where the
// interpolated water depth equals it; both placed between nodes (core/flow/water_clearance.hpp).
// A node's current is the weighted mean over the wet cells only, so water velocities are
// never smeared into land, nor land's zeros into water; obstacle nodes next to water keep
// the current of the wet cells around them, which water points between nodes interpolate.
void regrid_time(const RegridPlan& plan, const float* east, const float* north, const std::uint8_t* wet,
                 const float* level, const float* bed_depth, float* u, float* v, float* clearance,
                 std::uint8_t* obstacle);

// How far (cells) regrid measures clearances; beyond, they are held at this.
constexpr int kClearanceCells = 6;

}  // namespace tideplan
