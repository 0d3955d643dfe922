#include "core/solver/stage_target_value.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

namespace tideplan {
namespace {

// V_next at the site at each of its departures; M where a corner of the site's cell is
// unreachable.
std::vector<double> value_at_site(const ValueFunction& v, double x, double y) {
  const PlaneGrid& g = v.grid;
  if (!g.contains(x, y)) throw std::invalid_argument("stage_target_value: the site lies outside the grid");
  const double fi = g.fi(x), fj = g.fj(y);
  const int i0 = std::min(static_cast<int>(fi), g.nx - 2), j0 = std::min(static_cast<int>(fj), g.ny - 2);
  const double a = fi - i0, b = fj - j0;
  std::vector<double> out(v.departures.size());
  for (std::size_t k = 0; k < out.size(); ++k) {
    const float c[4] = {v.at(k, i0, j0), v.at(k, i0 + 1, j0), v.at(k, i0, j0 + 1), v.at(k, i0 + 1, j0 + 1)};
    const bool reachable = std::all_of(c, c + 4, [&](float x) { return v.reachable(x); });
    out[k] = reachable ? (1 - a) * (1 - b) * c[0] + a * (1 - b) * c[1] + (1 - a) * b * c[2] + a * b * c[3]
                       : v.unreachable_s;
  }
  return out;
}

}  // namespace

TargetValue stage_target_value(const ValueFunction& next, double site_x_m, double site_y_m, double survey_s,
                               bool may_wait) {
  auto times = std::make_shared<const std::vector<UtcSeconds>>(next.departures);
  std::vector<double> value = value_at_site(next, site_x_m, site_y_m);
  const double M = next.unreachable_s;
  // Waiting: the best of leaving at this layer and waiting for the next one; between layers V
  // is linear, so the best wait within a step ends at one of its layers.
  if (may_wait)
    for (std::size_t k = value.size() - 1; k-- > 0;)
      value[k] = std::min(value[k], value[k + 1] + ((*times)[k + 1] - (*times)[k]));
  auto leave = std::make_shared<const std::vector<double>>(std::move(value));
  return [times, leave, survey_s, M, may_wait](UtcSeconds arrival) {
    const std::vector<UtcSeconds>& t = *times;
    const std::vector<double>& v = *leave;
    const double d = arrival + survey_s;  // the next stage's departure
    if (d > t.back() + 1e-6) return M;
    if (d <= t.front()) {  // before the next stage's window: wait for it where waiting is allowed
      if (!(v.front() < M) || (!may_wait && d < t.front() - 1e-6)) return M;
      return survey_s + (t.front() - d) + v.front();
    }
    const std::size_t k = std::min<std::size_t>(std::upper_bound(t.begin(), t.end(), d) - t.begin(), t.size() - 1);
    // A layer without weight does not count (within a microsecond of the other): the last
    // reachable departure is itself a way on, whatever follows it.
    const double span = t[k] - t[k - 1], w = std::clamp((d - t[k - 1]) / span, 0.0, 1.0);
    const bool uses_before = (1 - w) * span > 1e-6, uses_after = w * span > 1e-6;
    if ((uses_before && !(v[k - 1] < M)) || (uses_after && !(v[k] < M))) return M;
    return survey_s + (uses_before ? (1 - w) * v[k - 1] : 0.0) + (uses_after ? w * v[k] : 0.0);
  };
}

}  // namespace tideplan
