#include "core/grid/grid_masks.hpp"

#include <algorithm>

namespace tideplan {

void dilate_mask(const PlaneGrid& g, const std::uint8_t* in, int radius, std::vector<std::uint8_t>& out,
                 int threads) {
  const int nx = g.nx, ny = g.ny;
  // Called twice per solver step: the scratch buffer is kept rather than allocated each time.
  static thread_local std::vector<std::uint8_t> rows;
  rows.resize(g.size());
  out.resize(g.size());
  std::uint8_t* const row_hits = rows.data();
  std::uint8_t* const hits = out.data();
  // The columns in blocks of this many, each a running count down its rows: the rows are read
  // contiguously (a column at a time strode the whole grid for every node).
  constexpr int kBlock = 64;
#pragma omp parallel num_threads(std::max(1, threads))
  {
    std::vector<int> prefix(nx + 1), count(kBlock);
#pragma omp for schedule(static)
    for (int j = 0; j < ny; ++j) {
      prefix[0] = 0;
      for (int i = 0; i < nx; ++i) prefix[i + 1] = prefix[i] + (in[g.index(i, j)] != 0);
      for (int i = 0; i < nx; ++i) {
        const int lo = std::max(0, i - radius), hi = std::min(nx, i + radius + 1);
        row_hits[g.index(i, j)] = prefix[hi] - prefix[lo] > 0;
      }
    }
#pragma omp for schedule(static)
    for (int i0 = 0; i0 < nx; i0 += kBlock) {
      const int m = std::min(kBlock, nx - i0);
      std::fill(count.begin(), count.end(), 0);
      for (int j = 0; j < std::min(ny, radius); ++j)  // rows 0 .. radius - 1: ahead of row 0's window
        for (int c = 0; c < m; ++c) count[c] += row_hits[g.index(i0 + c, j)];
      for (int j = 0; j < ny; ++j) {
        if (j + radius < ny)
          for (int c = 0; c < m; ++c) count[c] += row_hits[g.index(i0 + c, j + radius)];
        if (j - radius - 1 >= 0)
          for (int c = 0; c < m; ++c) count[c] -= row_hits[g.index(i0 + c, j - radius - 1)];
        for (int c = 0; c < m; ++c) hits[g.index(i0 + c, j)] = count[c] > 0;
      }
    }
  }
}

}  // namespace tideplan
