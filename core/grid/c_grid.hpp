#pragma once
// Arakawa C-grid currents (Delft3D-FLOW, ROMS): each velocity component lives on the faces
// of the cells it crosses, along the model's own grid directions.
#include <cmath>
#include <cstdint>
#include <vector>

namespace tideplan {

// A face value: whether the face is open to flow at that time, and its velocity.
struct FaceVelocity {
  bool wet = false;
  float value = 0;
};

// The velocity at the centre of cell (row, col) from its two faces in one direction: the
// mean over the faces that are wet. A face that is closed carries no velocity, so it is
// left out rather than counted as zero: water along a wall keeps its speed.
inline bool centre_velocity(FaceVelocity before, FaceVelocity after, float& out) {
  const int n = int(before.wet) + int(after.wet);
  out = n == 0 ? 0.0f : ((before.wet ? before.value : 0.0f) + (after.wet ? after.value : 0.0f)) / n;
  return n > 0;
}

// The model's grid directions at one cell: cosine and sine of the angle from true east to
// the xi axis, counter-clockwise. Worked out once per cell, not once per cell and time.
struct GridAxes {
  float cos = 1, sin = 0;
  static GridAxes at_angle(double angle_rad) {
    return {static_cast<float>(std::cos(angle_rad)), static_cast<float>(std::sin(angle_rad))};
  }
};

inline std::vector<GridAxes> grid_axes(const std::vector<double>& angles_rad) {
  std::vector<GridAxes> out(angles_rad.size());
  for (std::size_t p = 0; p < out.size(); ++p) out[p] = GridAxes::at_angle(angles_rad[p]);
  return out;
}

// Grid-direction components (u along xi, v along eta) to east/north.
inline void grid_to_east_north(GridAxes axes, float u_xi, float v_eta, float& east, float& north) {
  east = u_xi * axes.cos - v_eta * axes.sin;
  north = u_xi * axes.sin + v_eta * axes.cos;
}

}  // namespace tideplan
