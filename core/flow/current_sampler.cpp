#include "core/flow/current_sampler.hpp"

#include <algorithm>
#include <cmath>

#include "core/flow/water_clearance.hpp"

namespace tideplan {

CurrentSampler::CurrentSampler(const FlowField& flow) : f_(flow), clearance_(flow.clearance_m.data()) {
  const std::size_t n = flow.grid.size();
  layer_start_.resize(flow.times.size());
  for (std::size_t k = 0; k < flow.times.size(); ++k) layer_start_[k] = k * n;
  if (!flow.clearance_m.empty()) return;
  // Flags only: a layer whose flags are those of the time before shares its clearance, so that
  // a flow without obstacles (or with land that never changes) holds one layer, not one per
  // forecast time (exact case 2 at 801 points: 372 MiB and 145 distance transforms).
  std::vector<float> layer;
  for (std::size_t k = 0; k < flow.times.size(); ++k) {
    const std::uint8_t* flags = &flow.obstacle[k * n];
    if (k > 0 && std::equal(flags, flags + n, flags - n)) {
      layer_start_[k] = layer_start_[k - 1];
      continue;
    }
    clearance_from_flags(flow.grid, flags, FlowField::kFlagClearanceCells, layer);
    layer_start_[k] = flag_clearance_.size();
    flag_clearance_.insert(flag_clearance_.end(), layer.begin(), layer.end());
  }
  clearance_ = flag_clearance_.data();
}

double CurrentSampler::clearance(const FlowField::Bracket& br, double x, double y) const {
  const float *c0 = clearance_ + layer_start_[br.k0], *c1 = clearance_ + layer_start_[br.k1];
  if (!(br.w1 > 0) || c0 == c1) return clearance_at_point(f_.grid, c0, x, y);
  return clearance_between(f_.grid, c0, c1, br.w1, x, y);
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
