#include "planners/value_sampler.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <cmath>
#include <limits>

#include "core/plane_length.hpp"
#include "core/solver/shore_fit.hpp"
#include "core/solver/shore_points.hpp"

namespace tideplan {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// One axis of the node gradient; lo/hi are the neighbours' values (NaN when absent).
float axis_slope(float lo, float c, float hi, double h) {
  const bool has_lo = !std::isnan(lo), has_hi = !std::isnan(hi);
  if (has_lo && has_hi) {
    if ((lo <= c && c <= hi) || (hi <= c && c <= lo)) return static_cast<float>((hi - lo) / (2 * h));
    // A ridge or a trough along this axis: the upwind side is the lower neighbour.
    if (lo < c || hi < c) return lo <= hi ? static_cast<float>((c - lo) / h) : static_cast<float>((hi - c) / h);
    return 0.0f;  // a local minimum along the axis
  }
  if (has_lo) return static_cast<float>((c - lo) / h);
  if (has_hi) return static_cast<float>((hi - c) / h);
  return 0.0f;
}

}  // namespace

ValueSampler::ValueSampler(const ValueFunction& v, const CurrentSampler* water) : v_(v) {
  const std::vector<std::size_t> order = v.kept_in_time_order();
  for (const std::size_t k : order) {
    times_.push_back(v.kept_time(k));
    layers_.push_back(v.kept_layer(k));
  }
  if (water && !v.shore_edges.empty()) {
    if (v.shore_seconds.size() != v.kept_layers() * v.shore_edges.size() || !water->flow().grid.same_as(v.grid))
      throw std::logic_error("value sampler: shore points or flow grid do not match the value function");
    water_ = water;
    for (std::size_t k = 0; k < times_.size(); ++k) {
      shore_layers_.push_back(v.shore_layer(order[k]));
      water_at_layer_.push_back(water->flow().bracket(times_[k]));
    }
    edge_slot_.assign(edge_count(v.grid), -1);
    for (std::size_t e = 0; e < v.shore_edges.size(); ++e) edge_slot_[v.shore_edges[e]] = static_cast<std::int32_t>(e);
  }
  const PlaneGrid& g = v.grid;
  const std::size_t n = g.size(), layers = layers_.size();
  gx_.assign(n * layers, kNaN);
  gy_.assign(n * layers, kNaN);
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < layers; ++k) {
    const float* V = layers_[k];
    auto val = [&](int i, int j) {
      if (i < 0 || j < 0 || i >= g.nx || j >= g.ny) return kNaN;
      const float a = V[g.index(i, j)];
      return v.reachable(a) ? a : kNaN;
    };
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const float c = val(i, j);
        if (std::isnan(c)) continue;
        const std::size_t p = k * n + g.index(i, j);
        gx_[p] = axis_slope(val(i - 1, j), c, val(i + 1, j), g.dx_m);
        gy_[p] = axis_slope(val(i, j - 1), c, val(i, j + 1), g.dy_m);
      }
  }
}

std::optional<double> ValueSampler::node_value(UtcSeconds t, std::size_t p) const {
  const Bracket b = bracket(t);
  const float a = layers_[b.k0][p];
  if (!v_.reachable(a)) return std::nullopt;
  if (b.w1 == 0) return a;  // on a layer (or clamped): the next one does not matter
  const float c = layers_[b.k1][p];
  if (!v_.reachable(c)) return std::nullopt;
  return (1 - b.w1) * a + b.w1 * c;
}

std::optional<double> ValueSampler::value(UtcSeconds t, double x, double y) const { return sample(t, x, y, false); }

std::optional<double> ValueSampler::value_near_front(UtcSeconds t, double x, double y) const {
  return sample(t, x, y, true);
}

std::optional<double> ValueSampler::sample(UtcSeconds t, double x, double y, bool lend) const {
  const PlaneGrid& g = v_.grid;
  const double fi = g.fi(x), fj = g.fj(y);
  if (!(fi >= 0 && fj >= 0 && fi <= g.nx - 1 && fj <= g.ny - 1)) return std::nullopt;
  const int i0 = std::min(static_cast<int>(fi), g.nx - 2), j0 = std::min(static_cast<int>(fj), g.ny - 2);
  const double a = fi - i0, b = fj - j0;
  const std::size_t p = g.index(i0, j0), n = g.nx;
  const std::size_t corner[4] = {p, p + 1, p + n, p + n + 1};
  const double w[4] = {(1 - a) * (1 - b), a * (1 - b), (1 - a) * b, a * b};
  // With `lend`, a node reachable in only one of the bracketing layers lends that value.
  auto known = [&](std::size_t q) {
    std::optional<double> v = node_value(t, q);
    if (!v && lend) {
      const Bracket br = bracket(t);
      const float a = layers_[br.k0][q], b = layers_[br.k1][q];
      if (v_.reachable(a)) v = a;
      else if (v_.reachable(b)) v = b;
    }
    return v;
  };
  double sum = 0, wsum = 0;
  for (int c = 0; c < 4; ++c) {
    if (w[c] == 0) continue;
    if (const auto v = known(corner[c])) {
      sum += w[c] * *v;
      wsum += w[c];
    }
  }
  if (!(wsum > 0)) return std::nullopt;
  if (wsum > 1 - 1e-9) return sum / wsum;
  if (water_) return cut_cell(t, i0, j0, x, y, lend);
  // A cell the shoreline (or the reachable front) crosses: whether the point is in water is
  // the current sampler's to say; its value is fitted to the known nodes around.
  return shore_fit(g, i0, j0, x, y, [&](int i, int j, double& out) {
    const auto v = known(g.index(i, j));
    if (v) out = *v;
    return v.has_value();
  });
}

std::optional<double> ValueSampler::cut_cell(UtcSeconds t, int i0, int j0, double x, double y, bool lend) const {
  struct LayerClearance {  // the node clearances at a layer's time, as the solver had them
    const CurrentSampler& water;
    FlowField::Bracket at;
    float operator[](std::size_t p) const { return water.node_clearance(at, p); }
  };
  auto at_layer = [&](std::size_t k) {
    const float *V = layers_[k], *S = shore_layers_[k];
    return cut_cell_value(
        v_.grid, LayerClearance{*water_, water_at_layer_[k]}, i0, j0, x, y,
        [&](std::size_t q, double& out) {
          out = V[q];
          return v_.reachable(V[q]);
        },
        [&](std::size_t e, double& out) {
          const std::int32_t slot = edge_slot_[e];
          if (slot < 0) return false;
          out = S[slot];
          return v_.reachable(S[slot]);
        });
  };
  const Bracket br = bracket(t);
  const double a = at_layer(br.k0);
  if (br.w1 == 0) return std::isnan(a) ? std::nullopt : std::optional<double>(a);
  const double b = at_layer(br.k1);
  if (!std::isnan(a) && !std::isnan(b)) return (1 - br.w1) * a + br.w1 * b;
  // The front where the horizon cuts reachability off: the layer that reaches lends its value.
  if (lend && !std::isnan(a)) return a;
  if (lend && !std::isnan(b)) return b;
  return std::nullopt;
}

bool ValueSampler::descent(UtcSeconds t, double x, double y, double& ex, double& ey) const {
  const PlaneGrid& g = v_.grid;
  const double fi = g.fi(x), fj = g.fj(y);
  if (!(fi >= 0 && fj >= 0 && fi <= g.nx - 1 && fj <= g.ny - 1)) return false;
  const int i0 = std::min(static_cast<int>(fi), g.nx - 2), j0 = std::min(static_cast<int>(fj), g.ny - 2);
  const double a = fi - i0, b = fj - j0;
  const std::size_t p = g.index(i0, j0), n = g.nx, layer = g.size();
  const std::size_t corner[4] = {p, p + 1, p + n, p + n + 1};
  const double w[4] = {(1 - a) * (1 - b), a * (1 - b), (1 - a) * b, a * b};
  Bracket br = bracket(t);
  double sx = 0, sy = 0, wsum = 0;
  // A path running behind V's schedule can find no reachable corner (or a flat V) at its
  // time: it then takes the direction of the latest earlier layer that gives one (up to
  // kLookBack layers).
  constexpr int kLookBack = 6;
  for (int back = 0; back <= kLookBack && !(wsum > 0 && sx * sx + sy * sy > 0); ++back) {
    if (back > 0) {
      if (br.k0 == 0) break;
      br = {br.k0 - 1, br.k0 - 1, 0.0};
      sx = sy = wsum = 0;
    }
  for (int c = 0; c < 4; ++c) {
    const std::size_t q0 = br.k0 * layer + corner[c], q1 = br.k1 * layer + corner[c];
    // A corner reachable in only one of the two layers (the front where the horizon cuts
    // reachability off) lends that layer's gradient: paths near their arrival deadline
    // still need a direction there.
    float x0 = gx_[q0], x1 = br.w1 == 0 ? x0 : gx_[q1];
    float y0 = gy_[q0], y1 = br.w1 == 0 ? y0 : gy_[q1];
    if (std::isnan(x0)) x0 = x1, y0 = y1;
    if (std::isnan(x1)) x1 = x0, y1 = y0;
    if (std::isnan(x0)) continue;
    sx += w[c] * ((1 - br.w1) * x0 + br.w1 * x1);
    sy += w[c] * ((1 - br.w1) * y0 + br.w1 * y1);
    wsum += w[c];
  }
  }
  if (wsum <= 0) return false;
  const double norm = length(sx, sy);
  if (!(norm > 0)) return false;
  ex = -sx / norm;
  ey = -sy / norm;
  return true;
}

const ValueSampler& ValueSamplers::at(double speed) {
  const ValueFunction* v = value_function_for_speed(by_speed_, speed);
  if (!v) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "no value function for %.3f m/s", speed);
    throw std::logic_error(buf);
  }
  auto& made = made_[v];
  if (!made) made = std::make_unique<ValueSampler>(*v, water_);
  return *made;
}

}  // namespace tideplan
