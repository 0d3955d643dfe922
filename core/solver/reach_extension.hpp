#pragma once
// The edge of the reachable set. Water nodes that cannot reach the target before the horizon
// hold the time left (V is capped there); next to the reachable set they instead get V
// extended linearly from it (never below the time left), so that interpolation across the
// edge sees a smooth function. Without this, the kink of the cap is smeared a little at
// every step and the smear accumulates along the edge, which moves with the characteristics.
#include <cstdint>
#include <vector>

#include "core/grid/plane_grid.hpp"

namespace tideplan {

// V: values at one time (+inf on obstacles); reachable: 1 where V < time left. `rings`
// layers of nodes beyond the edge are extended; `min_slope` (s/m) is used where only one
// reachable node lies on a line. On `threads` OpenMP threads.
void extend_beyond_reach(const PlaneGrid& g, std::vector<float>& V, const std::vector<std::uint8_t>& reachable,
                         float cap, float min_slope, int rings, int threads = 1);

}  // namespace tideplan
