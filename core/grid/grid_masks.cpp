#include "core/grid/grid_masks.hpp"

#include <algorithm>

namespace tideplan {

void dilate_mask(const PlaneGrid& g, const std::uint8_t* in, int radius,
                 std::vector<std::uint8_t>& out) {
  const int nx = g.nx, ny = g.ny;
  // Called twice per solver step: scratch buffers are kept rather than allocated each time.
  static thread_local std::vector<std::uint8_t> rows;
  static thread_local std::vector<int> prefix;
  rows.resize(g.size());
  prefix.resize(std::max(nx, ny) + 1);
  for (int j = 0; j < ny; ++j) {
    prefix[0] = 0;
    for (int i = 0; i < nx; ++i) prefix[i + 1] = prefix[i] + (in[g.index(i, j)] != 0);
    for (int i = 0; i < nx; ++i) {
      const int lo = std::max(0, i - radius), hi = std::min(nx, i + radius + 1);
      rows[g.index(i, j)] = prefix[hi] - prefix[lo] > 0;
    }
  }
  out.resize(g.size());
  for (int i = 0; i < nx; ++i) {
    prefix[0] = 0;
    for (int j = 0; j < ny; ++j) prefix[j + 1] = prefix[j] + rows[g.index(i, j)];
    for (int j = 0; j < ny; ++j) {
      const int lo = std::max(0, j - radius), hi = std::min(ny, j + radius + 1);
      out[g.index(i, j)] = prefix[hi] - prefix[lo] > 0;
    }
  }
}

}  // namespace tideplan
