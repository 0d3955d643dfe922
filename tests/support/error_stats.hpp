#pragma once
// Error of a computed value function against an exact one, over the cells a case selects.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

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

}  // namespace tideplan::test
