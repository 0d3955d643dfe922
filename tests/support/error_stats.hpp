#pragma once
// Error of a computed value function against an exact one, over the cells a case selects.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/target.hpp"
#include "core/value_function.hpp"

namespace tideplan::test {

struct ErrorStats {
  double mean_rel = 0;  // mean of |V - V_exact| / V_exact
  double max_abs_s = 0;
  long count = 0;
  std::string str() const {
    char buf[128];
    std::snprintf(buf, sizeof buf, "mean rel %.4f %%, max %.2f s over %ld cells", 100 * mean_rel, max_abs_s, count);
    return buf;
  }
};

// exact(k, i, j) gives V_exact (s) or a negative number to skip the cell; cells with a
// zero exact value (inside the target) are skipped for the relative error. `stride`
// subsamples the grid to keep the exact evaluation cheap.
template <class Exact>
ErrorStats measure(const ValueFunction& V, Exact exact, int stride = 1) {
  ErrorStats e;
  double sum = 0;
  for (std::size_t k = 0; k < V.departures.size(); ++k)
    for (int j = 0; j < V.grid.ny; j += stride)
      for (int i = 0; i < V.grid.nx; i += stride) {
        const double ex = exact(k, i, j);
        if (!(ex > 0) || !std::isfinite(ex)) continue;
        const double err = std::fabs(V.at(k, i, j) - ex);
        sum += err / ex;
        e.max_abs_s = std::max(e.max_abs_s, err);
        ++e.count;
      }
  e.mean_rel = e.count ? sum / e.count : 0;
  return e;
}

// What physics allows: no vehicle reaches the disc sooner than (distance to it) / (r + max|v|).
// Counts the reachable node-layers below that bound and the nodes inside the disc whose V is
// not 0. The slack, 2e-4 of the bound (1 s in 5000 s), is the bicubic interpolation's own
// error where V is the bound itself (a straight path in still water: a cone); the failure
// this guards against was V at 58 % of the bound.
struct BoundCheck {
  long below_bound = 0, nonzero_in_target = 0, checked = 0;
  double worst_s = 0;  // largest shortfall below the bound
  int worst_k = -1, worst_i = -1, worst_j = -1;
  std::string str() const {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "%ld of %ld node-layers below the bound (worst %.2f s at layer %d, node %d, %d), %ld non-zero in the disc",
                  below_bound, checked, worst_s, worst_k, worst_i, worst_j, nonzero_in_target);
    return buf;
  }
};

inline BoundCheck check_lower_bound(const ValueFunction& V, const TargetDisc& target, double max_current_mps,
                                    double slack = 2e-4) {
  BoundCheck b;
  const double speed = V.speed_mps + max_current_mps;
  for (std::size_t k = 0; k < V.departures.size(); ++k)
    for (int j = 0; j < V.grid.ny; ++j)
      for (int i = 0; i < V.grid.nx; ++i) {
        const double v = V.at(k, i, j), d = target.distance_to_centre(V.grid.x(i), V.grid.y(j)) - target.radius_m;
        if (d <= 0) {
          b.nonzero_in_target += v != 0;
          continue;
        }
        if (!V.reachable(v)) continue;
        ++b.checked;
        const double shortfall = d / speed - v;
        if (shortfall > slack * d / speed + 1e-2) ++b.below_bound;
        if (shortfall > b.worst_s) b.worst_s = shortfall, b.worst_k = int(k), b.worst_i = i, b.worst_j = j;
      }
  return b;
}

}  // namespace tideplan::test
