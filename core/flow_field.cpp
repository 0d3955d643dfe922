#include "core/flow_field.hpp"

#include <algorithm>
#include <cmath>

namespace tideplan {

FlowField::Bracket FlowField::bracket(UtcSeconds t) const {
  if (times.size() == 1 || t <= times.front()) return {0, 0, 0.0};
  if (t >= times.back()) return {times.size() - 1, times.size() - 1, 0.0};
  const auto it = std::upper_bound(times.begin(), times.end(), t);
  const std::size_t k1 = static_cast<std::size_t>(it - times.begin());
  const std::size_t k0 = k1 - 1;
  return {k0, k1, (t - times[k0]) / (times[k1] - times[k0])};
}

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

void FlowField::obstacles_at(UtcSeconds t, std::vector<std::uint8_t>& mask) const {
  const Bracket b = bracket(t);
  const std::size_t n = grid.size();
  mask.resize(n);
  const std::uint8_t* m0 = &obstacle[b.k0 * n];
  const std::uint8_t* m1 = &obstacle[(b.w1 > 0 ? b.k1 : b.k0) * n];
  for (std::size_t p = 0; p < n; ++p) mask[p] = (m0[p] | m1[p]) ? 1 : 0;
}

double FlowField::max_speed_mps() const {
  double best = 0;
  for (std::size_t p = 0; p < u_mps.size(); ++p)
    if (!obstacle[p]) best = std::max(best, std::hypot(double(u_mps[p]), double(v_mps[p])));
  return best;
}

}  // namespace tideplan
