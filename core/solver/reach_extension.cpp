#include "core/solver/reach_extension.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tideplan {

void extend_beyond_reach(const PlaneGrid& g, std::vector<float>& V, const std::vector<std::uint8_t>& reachable,
                         float cap, float min_slope, int rings) {
  static thread_local std::vector<std::uint8_t> known;
  static thread_local std::vector<std::pair<std::size_t, float>> ghosts;
  known.assign(reachable.begin(), reachable.end());
  const float inf = std::numeric_limits<float>::infinity();
  constexpr int kDirs[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {-1, -1}, {1, -1}, {-1, 1}};
  for (int ring = 0; ring < rings; ++ring) {
    ghosts.clear();
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const std::size_t p = g.index(i, j);
        if (known[p] || !(V[p] < inf)) continue;
        float best = inf;
        for (const auto& d : kDirs) {
          const int qi = i + d[0], qj = j + d[1];
          if (qi < 0 || qj < 0 || qi >= g.nx || qj >= g.ny) continue;
          const std::size_t q = g.index(qi, qj);
          if (!known[q]) continue;
          const int ri = qi + d[0], rj = qj + d[1];
          const bool line = ri >= 0 && rj >= 0 && ri < g.nx && rj < g.ny && known[g.index(ri, rj)];
          const float step = std::hypot(d[0] * g.dx_m, d[1] * g.dy_m);
          const float e = line ? 2 * V[q] - V[g.index(ri, rj)] : V[q] + step * min_slope;
          best = std::min(best, e);
        }
        if (best < inf) ghosts.push_back({p, std::max(best, cap)});
      }
    for (const auto& [p, v] : ghosts) {
      V[p] = v;
      known[p] = 1;
    }
  }
}

}  // namespace tideplan
