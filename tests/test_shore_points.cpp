// The value function along banks (core/solver/shore_points.hpp). A straight channel 400 m wide
// with a current against the vehicle that weakens to nothing at the banks, 0.5 (1 - (2q/W)^2)
// m/s at q from the axis: the quickest way runs along a bank, where the vehicle makes its full
// speed. No current here ever helps, so V >= (distance to the disc) / r at every node; and V
// must not depend on where the grid's nodes fall. When foot points next to a bank were
// extrapolated from the first two rows of nodes, every step along it was credited with the
// difference between them, and V came out 5 % below that bound at 100 m, and 41 % below the
// graph search (whose paths keep to the nodes, half a cell off the bank).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

#include "core/solver/solver_settings.hpp"
#include "core/solver/value_solver.hpp"
#include "tests/support/fixtures.hpp"

using namespace tideplan;
using namespace tideplan::test;

namespace {

constexpr double kWidth = 400, kCurrent = 0.5, kOx = 1000, kOy = 3000, kLength = 8000;

// The channel along the axis through (kOx, kOy) at `angle_deg`, on a 10 km square at spacing h.
FlowField channel(double h, double angle_deg) {
  const int n = static_cast<int>(std::lround(10000 / h)) + 1;
  const double ex = std::cos(angle_deg * M_PI / 180), ey = std::sin(angle_deg * M_PI / 180);
  FlowField f = uniform_flow(n, n, h, every(3600, 6 * 3600), [](double) { return std::pair{0.0, 0.0}; });
  const std::size_t cells = f.grid.size();
  f.clearance_m.resize(cells * f.times.size());
  for (std::size_t k = 0; k < f.times.size(); ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double dx = i * h - kOx, dy = j * h - kOy, q = -dx * ey + dy * ex;
        const std::size_t p = k * cells + f.grid.index(i, j);
        f.clearance_m[p] = static_cast<float>(kWidth / 2 - std::fabs(q));
        f.obstacle[p] = !(f.clearance_m[p] > 0);
        const double profile = std::fabs(q) < kWidth / 2 ? 1 - std::pow(2 * q / kWidth, 2) : 0;
        f.u_mps[p] = static_cast<float>(-kCurrent * profile * ex);
        f.v_mps[p] = static_cast<float>(-kCurrent * profile * ey);
      }
  return f;
}

struct AxisValues {
  double v[3];      // on the axis, 1, 3 and 5 km from the channel's start
  double bound[3];  // distance to the disc / r
};

AxisValues solve_channel(double h, double angle_deg) {
  const FlowField f = channel(h, angle_deg);
  const double ex = std::cos(angle_deg * M_PI / 180), ey = std::sin(angle_deg * M_PI / 180);
  const TargetDisc target{kOx + kLength * ex, kOy + kLength * ey, 100};
  DepartureWindow w;
  w.start = 0, w.step_s = 600, w.count = 1, w.horizon_end = 5 * 3600;
  const ValueFunction V = solve_value_function(f, target, 1.0, w, SolverSettings{});
  AxisValues out{};
  const double s[3] = {1000, 3000, 5000};
  for (int k = 0; k < 3; ++k) {
    // V on the axis, bilinear between the nodes around it.
    const double x = kOx + s[k] * ex, y = kOy + s[k] * ey;
    const double fi = V.grid.fi(x), fj = V.grid.fj(y);
    const int i0 = static_cast<int>(fi), j0 = static_cast<int>(fj);
    const double a = fi - i0, b = fj - j0;
    out.v[k] = (1 - a) * (1 - b) * V.at(0, i0, j0) + a * (1 - b) * V.at(0, i0 + 1, j0) +
               (1 - a) * b * V.at(0, i0, j0 + 1) + a * b * V.at(0, i0 + 1, j0 + 1);
    out.bound[k] = std::hypot(target.x_m - x, target.y_m - y) - target.radius_m;
  }
  return out;
}

}  // namespace

TEST_CASE("shore points: a current that weakens to nothing at the banks, along the grid and at 20 degrees") {
  for (double angle : {0.0, 20.0}) {
    const AxisValues coarse = solve_channel(100, angle), fine = solve_channel(50, angle);
    for (int k = 0; k < 3; ++k) {
      INFO("angle " << angle << ", point " << k << ": V " << coarse.v[k] << " s at 100 m, " << fine.v[k]
                    << " s at 50 m, bound " << coarse.bound[k] << " s");
      CHECK(coarse.v[k] >= coarse.bound[k]);
      CHECK(fine.v[k] >= fine.bound[k]);
      // Along the grid the banks fall on nodes and V is the same at both spacings. Across it
      // V converges from above at first order (100 m: 7714 s, 50 m: 7388 s, 25 m: 7283 s from
      // the first point): paths along a bank that crosses cells obliquely keep a little off
      // it (issue 10 leaves this open, docs/solver.md).
      CHECK(std::fabs(coarse.v[k] - fine.v[k]) <= (angle == 0 ? 0.005 : 0.05) * fine.v[k]);
      // Getting from the axis to a bank across the current costs minutes, not the doubling
      // that holding the axis would (0.5 m/s against 1 m/s).
      CHECK(fine.v[k] <= fine.bound[k] + 600);
      CHECK(coarse.v[k] <= coarse.bound[k] + 800);
    }
  }
}
