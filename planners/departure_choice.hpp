#pragma once
// Choosing a departure time for one place from its value function's departure layers, within
// the allowed departure intervals, refined between layers (docs/planners.md):
// - best: t* = the earliest departure whose V is within departure_tie_tolerance_s of the
//   least V (ties go to the earliest); the least V is the discrete minimum refined by the
//   vertex of the parabola through it and its two neighbouring layers;
// - matching: the departure whose arrival t + V(t) equals a wanted arrival, with t + V(t)
//   linear between layers; the earliest such time, or, when no departure matches, the one
//   with the least mismatch (the earliest of equals).
// A layer counts only when the next layer is reachable too (see usable()); the window's last
// layer, when the horizon is given, only when a departure one step later could still arrive.
#include <algorithm>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

#include "core/clock.hpp"
#include "core/departure_window.hpp"

namespace tideplan {

// Departures whose V differ by at most this (s) count as ties for t*, and the earliest wins:
// noise at the level of the solver's rounding must not move t* by hours. It covers the
// heading optimisation (under 0.01 s per internal step, docs/solver.md, so some 0.2 s over a
// 20-step path) and float storage; it does not cover the solver's systematic differences
// between layers (those are bugs to fix in the solver). Ties are measured against the least V,
// never neighbour to neighbour, so a slow fall of V does not chain them (docs/planners.md).
constexpr double kDepartureTieFloorS = 1.0;
constexpr double kDepartureTieRelative = 1e-4;
inline double departure_tie_tolerance_s(double value_s) {
  return std::max(kDepartureTieFloorS, kDepartureTieRelative * value_s);
}

struct BestDeparture {
  bool found = false;
  UtcSeconds time = 0;
  double value_s = 0;  // V at that time
};

struct MatchedDeparture {
  bool found = false;
  UtcSeconds time = 0;
  double residual_s = 0;  // (t + V(t)) - wanted arrival: > 0 arrives late, 0 where matched
};

class DepartureChoice {
 public:
  // `layers`: the value function's departure times (increasing). `allowed` empty: all of
  // them; otherwise each interval is clipped to the layers' span (intervals outside it drop).
  // `horizon_end`: the value function's horizon (ValueFunction::horizon_end); +inf when not
  // known, and then the last layer is used wherever it is reachable.
  DepartureChoice(std::vector<UtcSeconds> layers, const std::vector<DepartureInterval>& allowed,
                  UtcSeconds horizon_end = std::numeric_limits<UtcSeconds>::infinity());

  bool empty() const { return spans_.empty(); }
  const std::vector<UtcSeconds>& layers() const { return layers_; }
  // values[k * stride] is V at layer k; a value is usable when < limit_s.
  BestDeparture best(const float* values, std::size_t stride, double limit_s) const;
  MatchedDeparture matching(const float* values, std::size_t stride, double limit_s,
                            UtcSeconds wanted_arrival) const;

 private:
  struct Span {
    UtcSeconds from, to;
    int first, last;  // layers within [from, to]; first > last when none
  };
  struct Sample {
    UtcSeconds t;
    double v;
    int layer;  // -1 for an interval end between layers
  };
  // A layer is used when V is reachable there and at the next layer: at the front where the
  // horizon cuts reachability off, the solver's V is biased low (its interpolation sees only
  // the reachable, nearer side), so the last reachable layer before an unreachable one is
  // left out (docs/planners.md). The window's last layer has no next layer: it is used when
  // t + step + V <= horizon (a departure one step later, with the same V, would still arrive),
  // or always when the horizon is not known.
  bool usable(const float* values, std::size_t stride, double limit_s, int k) const;
  // The samples of one span in time order: its ends (interpolated between layers when they
  // fall between them) and the layers inside; unusable ones skipped.
  void samples(const Span& s, const float* values, std::size_t stride, double limit_s,
               std::vector<Sample>& out) const;
  std::vector<UtcSeconds> layers_;
  std::vector<Span> spans_;
  UtcSeconds horizon_end_;
};

}  // namespace tideplan
