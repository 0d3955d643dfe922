#include "core/flow/flow_field.hpp"

#include <algorithm>
#include <cmath>

#include "core/flow/water_clearance.hpp"

namespace tideplan {

void FlowField::currents_at(UtcSeconds t, std::vector<float>& u, std::vector<float>& v) const {
  const Bracket b = bracket(t);
  const std::size_t n = grid.size();
  u.resize(n);
  v.resize(n);
  const float w1 = static_cast<float>(b.w1), w0 = 1.0f - w1;
  const float* u0 = &u_mps[b.k0 * n];
  const float* u1 = &u_mps[b.k1 * n];
  const float* v0 = &v_mps[b.k0 * n];
  const float* v1 = &v_mps[b.k1 * n];
  for (std::size_t p = 0; p < n; ++p) {
    u[p] = w0 * u0[p] + w1 * u1[p];
    v[p] = w0 * v0[p] + w1 * v1[p];
  }
}

void FlowField::clearances_at(UtcSeconds t, std::vector<float>& c) const {
  const Bracket b = bracket(t);
  const std::size_t n = grid.size();
  if (clearance_m.empty()) {
    // Flags only: each layer's implied clearance, linear in time like a given one.
    clearance_from_flags(grid, &obstacle[b.k0 * n], kFlagClearanceCells, c);
    if (b.w1 > 0 && !std::equal(&obstacle[b.k0 * n], &obstacle[b.k0 * n] + n, &obstacle[b.k1 * n])) {
      std::vector<float> c1;
      clearance_from_flags(grid, &obstacle[b.k1 * n], kFlagClearanceCells, c1);
      for (std::size_t p = 0; p < n; ++p) c[p] = static_cast<float>((1 - b.w1) * c[p] + b.w1 * c1[p]);
    }
    return;
  }
  c.resize(n);
  const float w1 = static_cast<float>(b.w1), w0 = 1.0f - w1;
  const float* c0 = &clearance_m[b.k0 * n];
  const float* c1 = &clearance_m[b.k1 * n];
  for (std::size_t p = 0; p < n; ++p) c[p] = w0 * c0[p] + w1 * c1[p];
}

void FlowField::obstacles_at(UtcSeconds t, std::vector<std::uint8_t>& mask) const {
  std::vector<float> c;
  clearances_at(t, c);
  mask.resize(c.size());
  for (std::size_t p = 0; p < c.size(); ++p) mask[p] = c[p] <= 0;
}

void FlowField::flags_from_clearance() {
  if (clearance_m.empty()) return;
  obstacle.resize(clearance_m.size());
  for (std::size_t p = 0; p < clearance_m.size(); ++p) obstacle[p] = clearance_m[p] <= 0;
}

bool FlowField::has_obstacles() const {
  if (std::any_of(obstacle.begin(), obstacle.end(), [](std::uint8_t o) { return o != 0; })) return true;
  return std::any_of(clearance_m.begin(), clearance_m.end(), [](float c) { return !(c > 0); });
}

double FlowField::max_speed_mps() const {
  // The largest u^2 + v^2 first (the squares of floats are exact in double, the sum rounded once),
  // then std::hypot only where the sum comes within rounding of it: the same result as hypot at
  // every node, without its cost at every node (0.1 s of a 0.5 s solve of exact case 2 at 201
  // points, which asks three times).
  const std::size_t n = u_mps.size();
  double most = 0;
  for (std::size_t p = 0; p < n; ++p) {
    const double u = u_mps[p], v = v_mps[p], s2 = u * u + v * v;
    if (!obstacle[p] && s2 > most) most = s2;  // NaN never counts, as in std::max(best, NaN)
  }
  if (!(most > 0)) return 0;
  const double near = most * (1 - 1e-12);
  double best = 0;
  for (std::size_t p = 0; p < n; ++p) {
    const double u = u_mps[p], v = v_mps[p];
    if (!obstacle[p] && u * u + v * v >= near) best = std::max(best, std::hypot(u, v));
  }
  return best;
}

}  // namespace tideplan
