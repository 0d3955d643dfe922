#include "core/flow/current_sampler.hpp"

#include <algorithm>
#include <cmath>

#include "core/flow/water_clearance.hpp"

namespace tideplan {

CurrentSampler::CurrentSampler(const FlowField& flow) : f_(flow), clearance_(flow.clearance_m.data()) {
  if (!flow.clearance_m.empty()) return;
  const std::size_t n = flow.grid.size();
  flag_clearance_.resize(n * flow.times.size());
  std::vector<float> layer;
  for (std::size_t k = 0; k < flow.times.size(); ++k) {
    clearance_from_flags(flow.grid, &flow.obstacle[k * n], FlowField::kFlagClearanceCells, layer);
    std::copy(layer.begin(), layer.end(), flag_clearance_.begin() + k * n);
  }
  clearance_ = flag_clearance_.data();
}

double CurrentSampler::clearance(const FlowField::Bracket& br, double x, double y) const {
  const std::size_t n = f_.grid.size();
  if (!(br.w1 > 0)) return clearance_at_point(f_.grid, clearance_ + br.k0 * n, x, y);
  return clearance_between(f_.grid, clearance_ + br.k0 * n, clearance_ + br.k1 * n, br.w1, x, y);
}

bool CurrentSampler::leg_is_clear(UtcSeconds t, double x0, double y0, double x1, double y1) const {
  return leg_in_water(f_.grid, [&](double x, double y) { return clearance(t, x, y); }, x0, y0, x1, y1);
}

bool CurrentSampler::leg_is_clear(UtcSeconds t0, UtcSeconds t1, double x0, double y0, double x1, double y1,
                                  double start_clearance, double* end_clearance) const {
  if (t0 == t1)
    return leg_in_water_along(
        f_.grid, [&](double x, double y, double) { return clearance(t0, x, y); }, x0, y0, x1, y1, start_clearance,
        end_clearance);
  const FlowField::Bracket a = f_.bracket(t0), b = f_.bracket(t1);
  if (a.k0 == b.k0 && a.k1 == b.k1) {  // within one forecast interval the weight is linear in time
    return leg_in_water_along(
        f_.grid,
        [&](double x, double y, double f) { return clearance({a.k0, a.k1, a.w1 + f * (b.w1 - a.w1)}, x, y); }, x0,
        y0, x1, y1, start_clearance, end_clearance);
  }
  return leg_in_water_along(
      f_.grid, [&](double x, double y, double f) { return clearance(t0 + f * (t1 - t0), x, y); }, x0, y0, x1, y1,
      start_clearance, end_clearance);
}

}  // namespace tideplan
