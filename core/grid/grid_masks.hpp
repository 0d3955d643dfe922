#pragma once
// Neighbourhood masks on a PlaneGrid, used to skip work far from obstacles or from the
// reachable set.
#include <cstdint>
#include <vector>

#include "core/grid/plane_grid.hpp"

namespace tideplan {

// out[p] = 1 where some node within `radius` cells (Chebyshev distance) has in[q] != 0.
// Separable running counts: O(nodes) whatever the radius, on `threads` OpenMP threads (the
// solver's own count: its steps call this twice between their parallel updates).
void dilate_mask(const PlaneGrid& grid, const std::uint8_t* in, int radius, std::vector<std::uint8_t>& out,
                 int threads = 1);

}  // namespace tideplan
