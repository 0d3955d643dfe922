#pragma once
// Exact value functions of ../reference/exact-solutions.md (cases 1 to 4), computed here
// independently of the solvers: closed forms or root finding on the reachable-set formula.
#include <vector>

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

// Case E (docs/solver.md, "Energy"): uniform steady current (wx, wy); the vehicle chooses its
// speed among speeds[k], a second at speed k costing rates[k], and may switch between them. One
// unit of cost buys the displacements of the disc of centre w / c_k and radius s_k / c_k for any
// k, and by switching their convex hull K; the least cost to the target disc is then K's gauge
// to it, max over unit n with h(n) > 0 of (n.D - R) / h(n), D = centre - x, h(n) =
// max_k (n.w + s_k) / c_k K's support function (convex duality); by a 1-D search over n. One
// speed at rate 1 gives case 1's time. K must hold the origin inside: some s_k > |w|.
double exact_energy_uniform(double x, double y, double cx, double cy, double R, double wx, double wy,
                            const std::vector<double>& speeds, const std::vector<double>& rates);
// The gauge behind case E for any set of moves: a second of move k at cost rate_k carries the
// vehicle anywhere within radius_mps of (wx_mps, wy_mps); switching freely between moves, the
// least cost from displacement (dx, dy) = centre - x to a disc of radius R is the convex hull's
// gauge. Travel depths with a current each and free changes of depth are such moves.
struct Move {
  double wx_mps, wy_mps, radius_mps, rate = 1;
};
double exact_hull_gauge(double dx, double dy, double R, const std::vector<Move>& moves);
// Case D (docs/solver.md, "Travel depth"): two depths with uniform steady currents moves[k]
// (radius the vehicle's speed), changing from depth `start` to the other taking change_s[other]
// seconds while drifting with the mean of the two currents. In a uniform current the legs at
// each depth add up in any order, so one change is never worse than several, and the least
// time is min(T_start, change_s + the gauge of the two discs' hull from D - drift), T_start
// case 1's time at the start depth. (With more depths this is the best single change only.)
double exact_depth_uniform(double x, double y, double cx, double cy, double R, const std::vector<Move>& moves,
                           std::size_t start, const std::vector<double>& change_s);
// The same without switching: the best single speed held straight to the disc,
// min_k c_k T_k with T_k case 1's time at speed k, over the speeds faster than the current.
double exact_energy_one_speed(double x, double y, double cx, double cy, double R, double wx, double wy,
                              const std::vector<double>& speeds, const std::vector<double>& rates);

}  // namespace tideplan::test
