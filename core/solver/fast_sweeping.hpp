#pragma once
// Gauss-Seidel sweeps over a grid in the 4 alternating orderings (+x+y, -x+y, -x-y, +x-y), the
// iteration of fast sweeping methods: characteristics in any direction are followed within
// one cycle of 4 sweeps.
#include <algorithm>

#include "core/grid/plane_grid.hpp"

namespace tideplan {

struct SweepResult {
  int sweeps = 0;
  double last_change = 0;  // largest change in the last full cycle
  bool converged = false;
};

// update(i, j) updates node (i, j) in place and returns the size of the change. Stops when
// a full cycle of the 4 orderings changed nothing by more than `tolerance`.
template <class Update>
SweepResult sweep_until_converged(const PlaneGrid& g, double tolerance, int max_sweeps, Update update) {
  constexpr int kOrders[4][2] = {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}};
  SweepResult r;
  double cycle_change = 0;
  for (int sweep = 0; sweep < max_sweeps; ++sweep) {
    const int si = kOrders[sweep % 4][0], sj = kOrders[sweep % 4][1];
    double change = 0;
    for (int jj = 0; jj < g.ny; ++jj) {
      const int j = sj > 0 ? jj : g.ny - 1 - jj;
      for (int ii = 0; ii < g.nx; ++ii) change = std::max(change, update(si > 0 ? ii : g.nx - 1 - ii, j));
    }
    cycle_change = sweep % 4 == 0 ? change : std::max(cycle_change, change);
    r.sweeps = sweep + 1;
    r.last_change = cycle_change;
    if (sweep % 4 == 3 && cycle_change <= tolerance) {
      r.converged = true;
      break;
    }
  }
  return r;
}

}  // namespace tideplan
