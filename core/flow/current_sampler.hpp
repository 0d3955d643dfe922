#pragma once
// The forecast current and obstacles anywhere in space and time, read the way the solver
// reads them: bilinear in space, linear in time; a point is blocked where the water
// clearance (core/flow/water_clearance.hpp) is not positive.
#include <algorithm>
#include <limits>
#include <vector>

#include "core/flow/flow_field.hpp"

namespace tideplan {

class CurrentSampler {
 public:
  explicit CurrentSampler(const FlowField& flow);
  const FlowField& flow() const { return f_; }
  // False outside the grid.
  bool current(UtcSeconds t, double x, double y, double& u, double& v) const {
    return current(f_.bracket(t), x, y, u, v);
  }
  // Signed distance (m) to the nearest obstacle boundary, > 0 in water; -1 outside the grid.
  double clearance(UtcSeconds t, double x, double y) const { return clearance(f_.bracket(t), x, y); }
  // The same at the time a bracket of the forecast times stands for (a caller marching in
  // time finds its bracket without a search).
  bool current(const FlowField::Bracket& br, double x, double y, double& u, double& v) const;
  double clearance(const FlowField::Bracket& br, double x, double y) const;
  // At node p, in float as FlowField::clearances_at gives the solver its layers.
  float node_clearance(const FlowField::Bracket& br, std::size_t p) const {
    const float w1 = static_cast<float>(br.w1), w0 = 1.0f - w1;
    return w0 * clearance_[layer_start_[br.k0] + p] + w1 * clearance_[layer_start_[br.k1] + p];
  }
  bool blocked(UtcSeconds t, double x, double y) const { return !(clearance(t, x, y) > 0); }
  // A straight leg is clear when no point of it is blocked.
  bool leg_is_clear(UtcSeconds t, double x0, double y0, double x1, double y1) const;
  // The same for a leg flown from t0 to t1: each point checked at the time the vehicle passes
  // it, as the solver checks its steps' legs (core/flow/water_clearance.hpp).
  // start_clearance: clearance(t0, x0, y0) when the caller has it (NaN: not known);
  // end_clearance, where given, receives clearance(t1, x1, y1) of a clear leg.
  bool leg_is_clear(UtcSeconds t0, UtcSeconds t1, double x0, double y0, double x1, double y1,
                    double start_clearance = std::numeric_limits<double>::quiet_NaN(),
                    double* end_clearance = nullptr) const;

 private:
  const FlowField& f_;
  std::vector<float> flag_clearance_;  // a flow of node flags only: the clearance they imply
  const float* clearance_;  // layers of [y][x]
  std::vector<std::size_t> layer_start_;  // per forecast time, where its layer starts in clearance_
};

// Inline: the flown approaches call it twice per integration step (core/solver/target_approach.cpp).
inline bool CurrentSampler::current(const FlowField::Bracket& br, double x, double y, double& u, double& v) const {
  const PlaneGrid& g = f_.grid;
  const double fi = g.fi(x), fj = g.fj(y);
  if (!(fi >= 0 && fj >= 0 && fi <= g.nx - 1 && fj <= g.ny - 1)) return false;
  const int i0 = std::min(static_cast<int>(fi), g.nx - 2), j0 = std::min(static_cast<int>(fj), g.ny - 2);
  const double a = fi - i0, b = fj - j0;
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

}  // namespace tideplan
