#pragma once
// Breadth-first flood over the 4-neighbours of an M x N grid of cells indexed n * M + m:
// which cells water (or the sea, or an estuary's inside) reaches from seed cells.
#include <cstdint>
#include <deque>
#include <vector>

namespace tideplan {

// `reached` holds 1 at the seeds on entry and at every cell reached on return;
// may_enter(from, to) says whether the flood may step from cell `from` to its neighbour `to`.
template <class MayEnter>
void flood_4_neighbours(int M, int N, std::vector<std::uint8_t>& reached, MayEnter may_enter) {
  std::deque<std::size_t> queue;
  for (std::size_t k = 0; k < reached.size(); ++k)
    if (reached[k]) queue.push_back(k);
  constexpr int dm[4] = {1, -1, 0, 0}, dn[4] = {0, 0, 1, -1};
  while (!queue.empty()) {
    const std::size_t k = queue.front();
    queue.pop_front();
    const int m = int(k % M), n = int(k / M);
    for (int d = 0; d < 4; ++d) {
      const int m2 = m + dm[d], n2 = n + dn[d];
      if (m2 < 0 || n2 < 0 || m2 >= M || n2 >= N) continue;
      const std::size_t k2 = std::size_t(n2) * M + m2;
      if (reached[k2] || !may_enter(k, k2)) continue;
      reached[k2] = 1;
      queue.push_back(k2);
    }
  }
}

}  // namespace tideplan
