#pragma once
// Exact value functions of ../reference/exact-solutions.md (cases 1 to 4), computed here
// independently of the solvers: closed forms or root finding on the reachable-set formula.
namespace tideplan::test {

// Case 1: uniform steady current (wx, wy), |w| < r; target disc (cx, cy, R).
double exact_uniform_steady(double x, double y, double cx, double cy, double R, double r, double wx,
                            double wy);

// Case 2: spatially uniform current w(t) = (w0 sin(2 pi t / P), wy); the first T >= 0 with
// |c - x - W(t, T)| <= r T + R, or +inf when none before t + T_max.
struct TideUniform {
  double w0 = 0.6, period_s = 44712, wy = 0.2;
  double drift_x(double t, double T) const;  // integral of w_x over [t, t + T]
};
double exact_tide_uniform(const TideUniform& tide, double t, double x, double y, double cx, double cy,
                          double R, double r, double T_max);

// Case 3: solid-body rotation about the target at the origin: V = max(|x| - R, 0) / r.
double exact_rotation(double x, double y, double R, double r);

// Case 4: no current, disc obstacle (ox, oy, rho): shortest path around the disc to the
// target centre, less R, over r.
double exact_disc_obstacle(double x, double y, double cx, double cy, double R, double r, double ox,
                           double oy, double rho);

}  // namespace tideplan::test
