#pragma once
// Arakawa C-grid currents (Delft3D-FLOW, ROMS): each velocity component lives on the faces
// of the cells it crosses, along the model's own grid directions.
#include <cmath>
#include <cstdint>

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

// Grid-direction components (u along xi, v along eta) to east/north, where `angle_rad` is the
// angle from true east to the xi axis, counter-clockwise.
inline void grid_to_east_north(double angle_rad, float u_xi, float v_eta, float& east, float& north) {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  east = static_cast<float>(u_xi * c - v_eta * s);
  north = static_cast<float>(u_xi * s + v_eta * c);
}

}  // namespace tideplan
