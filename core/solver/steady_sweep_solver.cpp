// Steady least-time problem  r |grad V| - grad V . v = 1  with a frozen current, by
// Gauss-Seidel fast sweeping in the 4 alternating orderings. The local solver is the
// first-order upwind (Godunov-type) update for this convex, anisotropic Hamiltonian: the
// characteristic through a node leaves it towards a point of one of the 8 triangles formed
// with its neighbours, V there is linear along the far edge, and the travel time to that
// point with the node's current is exact. The least such value over the triangles is the
// update; it is monotone and consistent, so the sweeps converge to the viscosity solution.
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/solver/fast_sweeping.hpp"
#include "core/solver/value_solver.hpp"
#include "core/flow/water_clearance.hpp"

namespace tideplan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Neighbour {
  int di, dj;
};
// Counter-clockwise ring: consecutive entries (and the last with the first) form triangles.
constexpr Neighbour kRing[8] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}};

// Least of tau(q) + V(q) for q on the edge from a (value va) to b (value vb), a and b given
// as displacements from the node; tau from the drift (wx, wy) and speed r. tau + linear V
// is convex along the edge (tau is the gauge of a convex set), so a golden-section search
// finds the minimum.
double edge_update(double ax, double ay, double va, double bx, double by, double vb, double wx,
                   double wy, double r) {
  auto f = [&](double lam) {
    const double qx = ax + lam * (bx - ax), qy = ay + lam * (by - ay);
    const double tau = arrival_time_uniform(qx, qy, wx, wy, r, 0.0);
    return tau + va + lam * (vb - va);
  };
  if (!(vb < kInf)) return f(0.0);
  if (!(va < kInf)) return f(1.0);
  double lo = 0, hi = 1;
  const double phi = 0.5 * (std::sqrt(5.0) - 1);
  double x1 = hi - phi * (hi - lo), x2 = lo + phi * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  for (int it = 0; it < 30; ++it) {
    if (f1 <= f2) {
      hi = x2, x2 = x1, f2 = f1;
      x1 = hi - phi * (hi - lo);
      f1 = f(x1);
    } else {
      lo = x1, x1 = x2, f1 = f2;
      x2 = lo + phi * (hi - lo);
      f2 = f(x2);
    }
  }
  return std::min({f1, f2, f(0.0), f(1.0)});
}

}  // namespace

std::vector<float> solve_steady_value(const PlaneGrid& g, const float* u, const float* v,
                                      const std::uint8_t* obstacle, const TargetDisc& target,
                                      double r, double unreachable_s, const SolverSettings& settings,
                                      SteadyReport* report, const float* clearance) {
  const std::size_t n = g.size();
  std::vector<double> V(n, kInf);
  std::vector<std::uint8_t> fixed(n, 0);
  // Nodes inside the disc, and those within a cell and a half of it, take the exact time
  // for a current uniform near the target, which removes the first-order error the
  // boundary would otherwise seed.
  const double near = 1.5 * std::max(g.dx_m, g.dy_m);
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const std::size_t p = g.index(i, j);
      if (obstacle[p]) {
        fixed[p] = 1;
        continue;
      }
      const double dx = target.x_m - g.x(i), dy = target.y_m - g.y(j);
      const double d = std::hypot(dx, dy);
      if (d <= target.radius_m) {
        V[p] = 0;
        fixed[p] = 1;
      } else if (d <= target.radius_m + near) {
        V[p] = arrival_time_uniform(dx, dy, u[p], v[p], r, target.radius_m);
      }
    }

  auto local_update = [&](int i, int j) {
    const std::size_t p = g.index(i, j);
    double best = V[p];
    const double wx = u[p], wy = v[p];
    double nv[8], nx_m[8], ny_m[8];
    for (int k = 0; k < 8; ++k) {
      const int ii = i + kRing[k].di, jj = j + kRing[k].dj;
      nx_m[k] = kRing[k].di * g.dx_m;
      ny_m[k] = kRing[k].dj * g.dy_m;
      nv[k] = (ii >= 0 && jj >= 0 && ii < g.nx && jj < g.ny) ? V[g.index(ii, jj)] : kInf;
    }
    for (int k = 0; k < 8; ++k) {
      const int k2 = (k + 1) % 8;
      if (!(nv[k] < kInf) && !(nv[k2] < kInf)) continue;
      if (nv[k] >= best && nv[k2] >= best) continue;  // cannot improve: tau > 0
      best = std::min(best, edge_update(nx_m[k], ny_m[k], nv[k], nx_m[k2], ny_m[k2], nv[k2], wx, wy, r));
    }
    const double change = V[p] < kInf ? V[p] - best : (best < kInf ? kInf : 0.0);
    V[p] = best;
    return change;
  };

  const SweepResult first = sweep_until_converged(g, settings.steady_tolerance_s, settings.steady_max_sweeps,
                                                  [&](int i, int j) { return fixed[g.index(i, j)] ? 0.0 : local_update(i, j); });
  SteadyReport rep;
  rep.sweeps = first.sweeps;
  rep.last_change_s = first.last_change;
  rep.converged = first.converged;

  // Second phase: the first-order answer seeds sweeps of the long-step semi-Lagrangian
  // update, which removes most of the first-order error (docs/solver.md).
  std::vector<float> out(n);
  for (std::size_t p = 0; p < n; ++p)
    out[p] = V[p] < kInf ? static_cast<float>(V[p]) : std::numeric_limits<float>::infinity();
  // Headings are re-optimised at every update, which leaves changes of order 1e-2 s that
  // no tolerance below that would ever see settle.
  std::vector<float> from_flags;
  if (!clearance) {
    clearance_from_flags(g, obstacle, FlowField::kFlagClearanceCells, from_flags);
    clearance = from_flags.data();
  }
  const bool has_obstacles = std::any_of(obstacle, obstacle + n, [](std::uint8_t o) { return o != 0; });
  rep.sweeps += refine_steady_semi_lagrangian(g, u, v, clearance, target, r, step_length_m(settings, g, has_obstacles),
                                              std::max(settings.steady_tolerance_s, 0.05),
                                              settings.steady_max_sweeps, out);
  for (std::size_t p = 0; p < n; ++p) {
    if (!std::isfinite(out[p])) out[p] = static_cast<float>(unreachable_s);
    else if (out[p] < 0) out[p] = 0;
  }
  if (report) *report = rep;
  return out;
}

}  // namespace tideplan
