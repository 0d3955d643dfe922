#include "planners/current_sampler.hpp"

#include <algorithm>
#include <cmath>

namespace tideplan {

bool CurrentSampler::current(UtcSeconds t, double x, double y, double& u, double& v) const {
  const PlaneGrid& g = f_.grid;
  const double fi = g.fi(x), fj = g.fj(y);
  if (!(fi >= 0 && fj >= 0 && fi <= g.nx - 1 && fj <= g.ny - 1)) return false;
  const int i0 = std::min(static_cast<int>(fi), g.nx - 2), j0 = std::min(static_cast<int>(fj), g.ny - 2);
  const double a = fi - i0, b = fj - j0;
  const FlowField::Bracket br = f_.bracket(t);
  const std::size_t n = g.nx, p0 = f_.at(br.k0, i0, j0), p1 = f_.at(br.k1, i0, j0);
  const double w[4] = {(1 - a) * (1 - b), a * (1 - b), (1 - a) * b, a * b};
  const std::size_t off[4] = {0, 1, n, n + 1};
  double su = 0, sv = 0;
  for (int c = 0; c < 4; ++c) {
    su += w[c] * ((1 - br.w1) * f_.u_mps[p0 + off[c]] + br.w1 * f_.u_mps[p1 + off[c]]);
    sv += w[c] * ((1 - br.w1) * f_.v_mps[p0 + off[c]] + br.w1 * f_.v_mps[p1 + off[c]]);
  }
  u = su;
  v = sv;
  return true;
}

bool CurrentSampler::blocked(UtcSeconds t, double x, double y) const {
  const PlaneGrid& g = f_.grid;
  const int i = static_cast<int>(std::lround(g.fi(x))), j = static_cast<int>(std::lround(g.fj(y)));
  if (i < 0 || j < 0 || i >= g.nx || j >= g.ny) return true;
  const FlowField::Bracket br = f_.bracket(t);
  return f_.obstacle[f_.at(br.k0, i, j)] || (br.w1 > 0 && f_.obstacle[f_.at(br.k1, i, j)]);
}

bool CurrentSampler::leg_is_clear(UtcSeconds t, double x0, double y0, double x1, double y1) const {
  const double len = std::hypot(x1 - x0, y1 - y0);
  const int n = 1 + static_cast<int>(len / (0.5 * std::min(f_.grid.dx_m, f_.grid.dy_m)));
  for (int k = 1; k <= n; ++k) {
    const double f = static_cast<double>(k) / n;
    if (blocked(t, x0 + f * (x1 - x0), y0 + f * (y1 - y0))) return false;
  }
  return true;
}

}  // namespace tideplan
