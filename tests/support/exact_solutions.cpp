#include "tests/support/exact_solutions.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace tideplan::test {

double exact_uniform_steady(double x, double y, double cx, double cy, double R, double r, double wx,
                            double wy) {
  const double dx = cx - x, dy = cy - y;
  const double d2 = dx * dx + dy * dy;
  if (d2 <= R * R) return 0;
  const double dw = dx * wx + dy * wy;
  const double k = r * r - (wx * wx + wy * wy);
  return (-(dw + r * R) + std::sqrt((dw + r * R) * (dw + r * R) + k * (d2 - R * R))) / k;
}

double TideUniform::drift_x(double t, double T) const {
  const double a = 2 * std::numbers::pi / period_s;
  return w0 / a * (std::cos(a * t) - std::cos(a * (t + T)));
}

double exact_tide_uniform(const TideUniform& tide, double t, double x, double y, double cx, double cy,
                          double R, double r, double T_max) {
  auto gap = [&](double T) {  // > 0 while the disc is out of reach
    return std::hypot(cx - x - tide.drift_x(t, T), cy - y - tide.wy * T) - r * T - R;
  };
  if (gap(0) <= 0) return 0;
  // gap(T) falls at most (r + max |w|) per second, so stepping by gap / that rate never
  // jumps over the first root.
  const double rate = r + std::hypot(tide.w0, tide.wy);
  double T = 0;
  while (T <= T_max) {
    const double g = gap(T);
    if (g <= 1e-6) break;
    T += std::max(g / rate, 1e-3);
  }
  if (T > T_max) return std::numeric_limits<double>::infinity();
  double lo = std::max(0.0, T - 1.0), hi = T;
  if (gap(lo) <= 0) lo = 0;
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (gap(mid) <= 0 ? hi : lo) = mid;
  }
  return hi;
}

double exact_rotation(double x, double y, double R, double r) { return std::max(std::hypot(x, y) - R, 0.0) / r; }

namespace {
// Shortest path from a to b around a disc (centre o, radius rho), both outside it.
double around_disc(double ax, double ay, double bx, double by, double ox, double oy, double rho) {
  const double ux = bx - ax, uy = by - ay;
  const double L2 = ux * ux + uy * uy;
  const double s = L2 > 0 ? std::clamp(((ox - ax) * ux + (oy - ay) * uy) / L2, 0.0, 1.0) : 0.0;
  const double px = ax + s * ux - ox, py = ay + s * uy - oy;
  if (std::hypot(px, py) >= rho) return std::sqrt(L2);  // the segment misses the disc
  const double da = std::hypot(ax - ox, ay - oy), db = std::hypot(bx - ox, by - oy);
  const double ta = std::sqrt(da * da - rho * rho), tb = std::sqrt(db * db - rho * rho);
  const double angle = std::acos(std::clamp(((ax - ox) * (bx - ox) + (ay - oy) * (by - oy)) / (da * db), -1.0, 1.0));
  const double arc = angle - std::acos(rho / da) - std::acos(rho / db);
  return ta + tb + rho * std::max(arc, 0.0);
}
}  // namespace

double exact_disc_obstacle(double x, double y, double cx, double cy, double R, double r, double ox,
                           double oy, double rho) {
  return std::max(around_disc(x, y, cx, cy, ox, oy, rho) - R, 0.0) / r;
}

double exact_hull_gauge(double dx, double dy, double R, const std::vector<Move>& moves) {
  if (dx * dx + dy * dy <= R * R) return 0;
  auto ratio = [&](double a) {  // (n.D - R) / h(n), -inf where h(n) <= 0
    const double nx = std::cos(a), ny = std::sin(a);
    double h = -std::numeric_limits<double>::infinity();
    for (const Move& m : moves) h = std::max(h, (nx * m.wx_mps + ny * m.wy_mps + m.radius_mps) / m.rate);
    return h > 0 ? (nx * dx + ny * dy - R) / h : -std::numeric_limits<double>::infinity();
  };
  // A scan, then golden sections round the best: the ratio is smooth between the angles where
  // the move of h's maximum changes.
  const int scan = 7200;
  int best = 0;
  for (int m = 1; m < scan; ++m)
    if (ratio(2 * std::numbers::pi * m / scan) > ratio(2 * std::numbers::pi * best / scan)) best = m;
  double lo = 2 * std::numbers::pi * (best - 1) / scan, hi = 2 * std::numbers::pi * (best + 1) / scan;
  const double phi = 0.5 * (std::sqrt(5.0) - 1);
  for (int it = 0; it < 60; ++it) {
    const double a = hi - phi * (hi - lo), b = lo + phi * (hi - lo);
    if (ratio(a) > ratio(b)) hi = b;
    else lo = a;
  }
  return std::max(0.0, ratio(0.5 * (lo + hi)));
}

double exact_energy_uniform(double x, double y, double cx, double cy, double R, double wx, double wy,
                            const std::vector<double>& speeds, const std::vector<double>& rates) {
  std::vector<Move> moves;
  for (std::size_t k = 0; k < speeds.size(); ++k) moves.push_back({wx, wy, speeds[k], rates[k]});
  return exact_hull_gauge(cx - x, cy - y, R, moves);
}

double exact_depth_uniform(double x, double y, double cx, double cy, double R, const std::vector<Move>& moves,
                           std::size_t start, const std::vector<double>& change_s) {
  const Move& a = moves[start];
  double best = exact_uniform_steady(x, y, cx, cy, R, a.radius_mps, a.wx_mps, a.wy_mps);
  for (std::size_t b = 0; b < moves.size(); ++b) {
    if (b == start) continue;
    const double tau = change_s[b];
    const double ox = 0.5 * (a.wx_mps + moves[b].wx_mps) * tau, oy = 0.5 * (a.wy_mps + moves[b].wy_mps) * tau;
    best = std::min(best, tau + exact_hull_gauge(cx - x - ox, cy - y - oy, R, {a, moves[b]}));
  }
  return best;
}

double exact_energy_one_speed(double x, double y, double cx, double cy, double R, double wx, double wy,
                              const std::vector<double>& speeds, const std::vector<double>& rates) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < speeds.size(); ++k) {
    const double T = std::hypot(wx, wy) < speeds[k] ? exact_uniform_steady(x, y, cx, cy, R, speeds[k], wx, wy)
                                                    : std::numeric_limits<double>::infinity();
    best = std::min(best, rates[k] * T);
  }
  return best;
}

}  // namespace tideplan::test
