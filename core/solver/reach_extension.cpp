#include "core/solver/reach_extension.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tideplan {

void extend_beyond_reach(const PlaneGrid& g, std::vector<float>& V, const std::vector<std::uint8_t>& reachable,
                         float cap, float min_slope, int rings, int threads) {
  static thread_local std::vector<std::uint8_t> known;
  static thread_local std::vector<float> ghost;  // a ring's new values (inf: none), set together
  known.assign(reachable.begin(), reachable.end());
  const float inf = std::numeric_limits<float>::infinity();
  ghost.assign(g.size(), inf);
  std::uint8_t* const kn = known.data();
  float* const gh = ghost.data();
  constexpr int kDirs[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {-1, -1}, {1, -1}, {-1, 1}};
  float steps[8];
  for (int d = 0; d < 8; ++d) steps[d] = std::hypot(kDirs[d][0] * g.dx_m, kDirs[d][1] * g.dy_m);
  for (int ring = 0; ring < rings; ++ring) {
    // Each node's ghost from the values known before this ring only, so the rows are independent.
#pragma omp parallel for schedule(static) num_threads(std::max(1, threads))
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const std::size_t p = g.index(i, j);
        if (kn[p] || !(V[p] < inf)) continue;
        float best = inf;
        for (int d = 0; d < 8; ++d) {
          const int qi = i + kDirs[d][0], qj = j + kDirs[d][1];
          if (qi < 0 || qj < 0 || qi >= g.nx || qj >= g.ny) continue;
          const std::size_t q = g.index(qi, qj);
          if (!kn[q]) continue;
          const int ri = qi + kDirs[d][0], rj = qj + kDirs[d][1];
          const bool line = ri >= 0 && rj >= 0 && ri < g.nx && rj < g.ny && kn[g.index(ri, rj)];
          const float e = line ? 2 * V[q] - V[g.index(ri, rj)] : V[q] + steps[d] * min_slope;
          best = std::min(best, e);
        }
        if (best < inf) gh[p] = std::max(best, cap);
      }
#pragma omp parallel for schedule(static) num_threads(std::max(1, threads))
    for (std::size_t p = 0; p < g.size(); ++p)
      if (gh[p] < inf) {
        V[p] = gh[p];
        kn[p] = 1;
        gh[p] = inf;
      }
  }
}

}  // namespace tideplan
