// Gauss-Seidel sweeps of the semi-Lagrangian update on a steady problem (the current frozen):
// the steady back end of the step in core/solver/semi_lagrangian_step.hpp.
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/grid/grid_masks.hpp"
#include "core/solver/fast_sweeping.hpp"
#include "core/solver/semi_lagrangian_step.hpp"
#include "core/solver/value_solver.hpp"

namespace tideplan {

using namespace semi_lagrangian;


// Gauss-Seidel sweeps of the same semi-Lagrangian update on a steady problem: V(x) =
// min over headings of [tau + V(foot)], in place, in the 4 alternating orderings. Started
// from the first-order fast-sweeping solution, it converges in a few sweeps to the long-step
// scheme's answer, whose interpolation error is spread over steps of several cells.
int refine_steady_semi_lagrangian(const PlaneGrid& g, const float* u, const float* v, const float* clearance,
                                  const TargetDisc& target, double r, double step_length_m, double tolerance_s,
                                  int max_sweeps, std::vector<float>& V) {
  const std::size_t n = g.size();
  double vmax = 0;
  for (std::size_t p = 0; p < n; ++p)
    if (clearance[p] > 0) vmax = std::max(vmax, std::hypot(double(u[p]), double(v[p])));
  const double tau = step_length_m / (r + vmax);
  const double cell = std::min(g.dx_m, g.dy_m);
  std::vector<std::uint8_t> shore(n), near_obstacle, may_reach(n, 1);
  for (std::size_t p = 0; p < n; ++p) shore[p] = clearance[p] < cell;
  const int reach_cells = 2 + static_cast<int>(std::ceil((r + vmax) * tau / cell));
  dilate_mask(g, shore.data(), reach_cells, near_obstacle);
  std::vector<float> hx(n, std::numeric_limits<float>::quiet_NaN()), hy(n, 0.0f);
  std::vector<std::uint8_t> in_target(n);
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) in_target[g.index(i, j)] = target.contains(g.x(i), g.y(j));
  for (std::size_t p = 0; p < n; ++p)
    if (in_target[p]) V[p] = kInTarget;
  const Step s{g, V.data(), u, v, u, v, clearance, clearance, near_obstacle.data(), may_reach.data(), tau, r, vmax,
               target, disc_zone_m2(g, target), 1 / g.dx_m, 1 / g.dy_m, double(kInvalid), 0.0, 0, false};
  // Values only ever decrease, as in fast sweeping: the iteration is monotone and cannot
  // cycle between two headings of nearly equal cost.
  return sweep_until_converged(g, tolerance_s, max_sweeps, [&](int i, int j) {
           const std::size_t p = g.index(i, j);
           if (in_target[p] || !(clearance[p] > 0)) return 0.0;
           const float updated = update_node(s, i, j, hx[p], hy[p]);
           if (!(updated < V[p])) return 0.0;
           const double change = double(V[p]) - updated;
           V[p] = updated;
           return change;
         }).sweeps;
}

}  // namespace tideplan
