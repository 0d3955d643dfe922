#pragma once
// One midpoint step of a vehicle holding a heading through the water in the forecast current:
// how the look-ahead paths, the polished paths and the energy paths' step fly their legs.
#include "core/flow/current_sampler.hpp"

namespace tideplan {

// A step's end within this of a leg's or knot's time is at that time: at epoch seconds
// (~1.5e9 s) a double resolves 2.4e-7 s, and a smaller slack would leave steps of nothing there.
inline constexpr double kStepTimeSlack_s = 1e-3;

// From (t, x, y), where the current is (u, v), at speed r along (ex, ey) for dt: the end
// (xf, yf), the current sampled again at the step's midpoint; false where that lies outside
// the forecast.
inline bool midpoint_step(const CurrentSampler& current, UtcSeconds t, double x, double y, double u, double v,
                          double r, double ex, double ey, double dt, double& xf, double& yf) {
  double um, vm;
  const double xm = x + 0.5 * dt * (u + r * ex), ym = y + 0.5 * dt * (v + r * ey);
  if (!current.current(t + 0.5 * dt, xm, ym, um, vm)) return false;
  xf = x + dt * (um + r * ex), yf = y + dt * (vm + r * ey);
  return true;
}

}  // namespace tideplan
