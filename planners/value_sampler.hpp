#pragma once
// V(t, x) and its descent direction anywhere in the window, from the nodes and departure
// layers of a ValueFunction: bilinear in space over reachable nodes only, linear in time.
// Values after the last departure layer are those of the last layer (the solve stage keeps
// no layers beyond the window; docs/planners.md).
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "core/time_bracket.hpp"
#include "core/value_function.hpp"

namespace tideplan {

class ValueSampler {
 public:
  explicit ValueSampler(const ValueFunction& v);

  const ValueFunction& value_function() const { return v_; }
  // V at (t, x) in seconds; nullopt where the target cannot be reached (a point counts as
  // unreachable when the reachable corners of its cell weigh less than half).
  std::optional<double> value(UtcSeconds t, double x, double y) const;
  // As value(), but a corner reachable in only one of the two bracketing layers (the front
  // where the horizon cuts reachability off) lends that layer's value: for paths close to
  // their arrival deadline.
  std::optional<double> value_near_front(UtcSeconds t, double x, double y) const;
  // V at node p and time t, linear between the two bracketing layers; nullopt when either is
  // unreachable.
  std::optional<double> node_value(UtcSeconds t, std::size_t p) const;
  // The optimal heading's direction -grad V / |grad V| at (t, x); false where unknown.
  bool descent(UtcSeconds t, double x, double y, double& ex, double& ey) const;

  using Bracket = TimeBracket;
  Bracket bracket(UtcSeconds t) const { return bracket_time(v_.departures, t); }

 private:
  std::optional<double> sample(UtcSeconds t, double x, double y, bool lend) const;
  const ValueFunction& v_;
  // Node gradients per layer (NaN where V is unreachable): central differences where V is
  // monotone along the axis, otherwise one-sided towards the lower reachable neighbour, so
  // that across a ridge (paths splitting around an island) a node commits to one side and
  // next to land no difference reaches into it (docs/planners.md).
  std::vector<float> gx_, gy_;
};

// One sampler per vehicle speed of a set of value functions, made when first asked for.
class ValueSamplers {
 public:
  explicit ValueSamplers(const std::vector<ValueFunction>& by_speed) : by_speed_(by_speed) {}
  // std::logic_error when there is no value function of that speed (the request promised one).
  const ValueSampler& at(double speed);

 private:
  const std::vector<ValueFunction>& by_speed_;
  std::map<const ValueFunction*, std::unique_ptr<ValueSampler>> made_;
};

}  // namespace tideplan
