#pragma once
// The forecast current and obstacles anywhere in space and time, read the way the solver
// reads them: bilinear in space, linear in time, an obstacle node blocks whatever lies
// nearest to it (in either bracketing forecast layer).
#include "core/flow_field.hpp"

namespace tideplan {

class CurrentSampler {
 public:
  explicit CurrentSampler(const FlowField& flow) : f_(flow) {}
  const FlowField& flow() const { return f_; }
  // False outside the grid.
  bool current(UtcSeconds t, double x, double y, double& u, double& v) const;
  bool blocked(UtcSeconds t, double x, double y) const;  // true outside the grid too
  // A straight leg is clear when no point of it, sampled every half cell, is blocked.
  bool leg_is_clear(UtcSeconds t, double x0, double y0, double x1, double y1) const;

 private:
  const FlowField& f_;
};

}  // namespace tideplan
