#pragma once
// One forecast time from the model grid to the solver's grid: currents interpolated over wet
// model cells only, rotated to the projected axes, and the cells the vehicle cannot use.
#include <cstdint>
#include <vector>

#include "core/curvilinear_interpolation.hpp"

namespace tideplan {

struct RegridRules {
  bool model_land = true;     // dry or land model cells are obstacles
  bool outside_model = true;  // nodes outside the model grid are obstacles
  double min_depth_m = 0;     // water shallower than this (bed depth + water level) is an obstacle
};

struct RegridPlan {
  const CurvilinearInterpolation* interpolation = nullptr;
  // Per node, cosine and sine of the angle (counter-clockwise) from the projected x axis to
  // true east: an east/north vector is rotated by +this angle to get x/y components.
  std::vector<float> east_cos, east_sin;
  std::vector<std::uint8_t> fixed_obstacle;  // polygons, outside the area: at every time
  RegridRules rules;
};

// Model fields of one time (model cells; `level` and `bed_depth` may be null) to node
// currents u, v (m/s along x, y) and obstacle flags. A node is water when the model cell
// nearest to it (largest bilinear weight) is wet, so land and dry areas keep the model's
// footprint, a single dry cell included; its current is then the weighted mean over the wet
// cells only, so water velocities are never smeared into land, nor land's zeros into water.
void regrid_time(const RegridPlan& plan, const float* east, const float* north, const std::uint8_t* wet,
                 const float* level, const float* bed_depth, float* u, float* v, std::uint8_t* obstacle);

}  // namespace tideplan
