#include "tests/support/reference_shooting.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tideplan::test {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDeg = M_PI / 180;
}  // namespace

ShootingReference::ShootingReference(const FlowField& flow, const TargetDisc& target, double speed_mps,
                                     const ShootingOptions& options)
    : flow_(flow), target_(target), r_(speed_mps), opt_(options) {}

// Bilinear weights and the layer bracket, done here rather than shared with anything else.
bool ShootingReference::current(double t, double x, double y, double& u, double& v) const {
  const PlaneGrid& g = flow_.grid;
  const double fi = (x - g.x0_m) / g.dx_m, fj = (y - g.y0_m) / g.dy_m;
  if (!(fi >= 0 && fj >= 0 && fi <= g.nx - 1 && fj <= g.ny - 1)) return false;
  const int i0 = std::min(static_cast<int>(fi), g.nx - 2), j0 = std::min(static_cast<int>(fj), g.ny - 2);
  const double a = fi - i0, b = fj - j0;
  const std::vector<double>& T = flow_.times;
  std::size_t k0 = 0, k1 = 0;
  double w1 = 0;
  if (T.size() > 1 && t > T.front()) {
    if (t >= T.back()) {
      k0 = k1 = T.size() - 1;
    } else {
      k1 = static_cast<std::size_t>(std::upper_bound(T.begin(), T.end(), t) - T.begin());
      k0 = k1 - 1;
      w1 = (t - T[k0]) / (T[k1] - T[k0]);
    }
  }
  const std::size_t n = g.size(), p = static_cast<std::size_t>(j0) * g.nx + i0;
  const std::size_t c[4] = {p, p + 1, p + g.nx, p + g.nx + 1};
  const double w[4] = {(1 - a) * (1 - b), a * (1 - b), (1 - a) * b, a * b};
  u = v = 0;
  for (int m = 0; m < 4; ++m) {
    u += w[m] * ((1 - w1) * flow_.u_mps[k0 * n + c[m]] + w1 * flow_.u_mps[k1 * n + c[m]]);
    v += w[m] * ((1 - w1) * flow_.v_mps[k0 * n + c[m]] + w1 * flow_.v_mps[k1 * n + c[m]]);
  }
  return std::isfinite(u) && std::isfinite(v);
}

bool ShootingReference::in_water(double t, double x, double y) const {
  const PlaneGrid& g = flow_.grid;
  const double fi = (x - g.x0_m) / g.dx_m, fj = (y - g.y0_m) / g.dy_m;
  if (!(fi >= 0 && fj >= 0 && fi <= g.nx - 1 && fj <= g.ny - 1)) return false;
  const int i0 = std::min(static_cast<int>(fi), g.nx - 2), j0 = std::min(static_cast<int>(fj), g.ny - 2);
  const double a = fi - i0, b = fj - j0;
  const std::size_t n = g.size(), p = static_cast<std::size_t>(j0) * g.nx + i0;
  const std::size_t c[4] = {p, p + 1, p + g.nx, p + g.nx + 1};
  const double w[4] = {(1 - a) * (1 - b), a * (1 - b), (1 - a) * b, a * b};
  // Nearest layer for node flags; the clearance, where there is one, linear in time.
  const std::vector<double>& T = flow_.times;
  const std::size_t k1 = std::min<std::size_t>(
      T.size() - 1, static_cast<std::size_t>(std::upper_bound(T.begin(), T.end(), t) - T.begin()));
  const std::size_t k0 = k1 > 0 ? k1 - 1 : 0;
  const double w1 = k1 > k0 ? std::clamp((t - T[k0]) / (T[k1] - T[k0]), 0.0, 1.0) : 0.0;
  if (flow_.clearance_m.empty()) {
    const std::size_t k = w1 < 0.5 ? k0 : k1;
    const int ni = i0 + (a > 0.5), nj = j0 + (b > 0.5);
    return !flow_.obstacle[k * n + static_cast<std::size_t>(nj) * g.nx + ni];
  }
  double c_m = 0;
  for (int m = 0; m < 4; ++m)
    c_m += w[m] * ((1 - w1) * flow_.clearance_m[k0 * n + c[m]] + w1 * flow_.clearance_m[k1 * n + c[m]]);
  return c_m > 0;
}

double ShootingReference::try_law(double t0, double x, double y, double theta0, double rate, double limit) const {
  const double h = opt_.step_s, R2 = target_.radius_m * target_.radius_m;
  double t = t0;
  while (t - t0 < limit) {
    const double dx = x - target_.x_m, dy = y - target_.y_m;
    if (dx * dx + dy * dy <= R2) return t - t0;
    const double th = (theta0 + rate * (t - t0)) * kDeg, hx = std::cos(th), hy = std::sin(th);
    double u, v, um, vm;
    if (!current(t, x, y, u, v)) return kInf;
    const double xm = x + 0.5 * h * (u + r_ * hx), ym = y + 0.5 * h * (v + r_ * hy);
    if (!current(t + 0.5 * h, xm, ym, um, vm)) return kInf;
    const double nx = x + h * (um + r_ * hx), ny = y + h * (vm + r_ * hy);
    // The last step: the time into the disc along it, linearly.
    const double ex = nx - target_.x_m, ey = ny - target_.y_m;
    if (ex * ex + ey * ey <= R2) {
      const double mx = nx - x, my = ny - y, A = mx * mx + my * my, B = dx * mx + dy * my,
                   C = dx * dx + dy * dy - R2;
      const double f = A > 0 ? (-B - std::sqrt(std::max(0.0, B * B - A * C))) / A : 1.0;
      return t - t0 + std::clamp(f, 0.0, 1.0) * h;
    }
    x = nx, y = ny, t += h;
    if (!in_water(t, x, y)) return kInf;
  }
  return kInf;
}

double ShootingReference::least_time(double t0, double x, double y) const {
  if (std::hypot(x - target_.x_m, y - target_.y_m) <= target_.radius_m) return 0;
  if (!in_water(t0, x, y)) return kInf;
  double best = kInf, b0 = 0, b1 = 0;
  for (double th = 0; th < 360; th += opt_.heading_step_deg)
    for (double rate = -opt_.rate_max_deg_s; rate <= opt_.rate_max_deg_s + 1e-12; rate += opt_.rate_step_deg_s) {
      const double T = try_law(t0, x, y, th, rate, std::min(best, opt_.max_time_s));
      if (T < best) best = T, b0 = th, b1 = rate;
    }
  if (!std::isfinite(best)) return best;
  // Local refinement: a pattern search halving its steps.
  double d0 = opt_.heading_step_deg, d1 = opt_.rate_step_deg_s;
  for (int level = 0; level < 6; ++level, d0 *= 0.5, d1 *= 0.5)
    for (bool moved = true; moved;) {
      moved = false;
      const double cand[4][2] = {{b0 + d0, b1}, {b0 - d0, b1}, {b0, b1 + d1}, {b0, b1 - d1}};
      for (const auto& c : cand) {
        const double T = try_law(t0, x, y, c[0], c[1], best);
        if (T < best - 1e-9) best = T, b0 = c[0], b1 = c[1], moved = true;
      }
    }
  return best;
}

std::vector<double> ShootingReference::least_times(const std::vector<std::array<double, 3>>& queries) const {
  std::vector<double> out(queries.size());
  const long count = static_cast<long>(queries.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (long k = 0; k < count; ++k) out[k] = least_time(queries[k][0], queries[k][1], queries[k][2]);
  return out;
}

}  // namespace tideplan::test
