#pragma once
// V(t, x) and its descent direction anywhere from the window's start to its horizon, from
// the nodes and layers of a ValueFunction (its departures, then its en-route layers):
// bilinear in space over reachable nodes only, linear in time. Past the last layer, that
// layer's values (a value function without en-route layers ends at the last departure).
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "core/flow/current_sampler.hpp"
#include "core/time_bracket.hpp"
#include "core/value_function.hpp"

namespace tideplan {

class ValueSampler {
 public:
  // With `water` (the flow the value function was solved on) and the value function's shore
  // points, a cell the shoreline cuts is interpolated as the solver did (linear over its water
  // polygon, core/solver/shore_points.hpp); otherwise V is fitted to the water nodes around.
  explicit ValueSampler(const ValueFunction& v, const CurrentSampler* water = nullptr);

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
  // Between the value function's kept layers (departures and en route) in order of time.
  Bracket bracket(UtcSeconds t) const { return bracket_time(times_, t); }
  // Those layers and their times, in order of time.
  const std::vector<UtcSeconds>& kept_times() const { return times_; }
  const std::vector<const float*>& kept_layers() const { return layers_; }

 private:
  std::optional<double> sample(UtcSeconds t, double x, double y, bool lend) const;
  // In the cut cell (i0, j0): each bracketing layer over its water polygon, linear in time.
  std::optional<double> cut_cell(UtcSeconds t, int i0, int j0, double x, double y, bool lend) const;
  const ValueFunction& v_;
  // Every layer a path is steered by: the departures, then the en-route layers.
  std::vector<UtcSeconds> times_;
  std::vector<const float*> layers_;
  // With shore points: each layer's values, the flow's bracket of its time, and each grid
  // edge's place among the shore edges (-1: none); empty without.
  const CurrentSampler* water_ = nullptr;
  std::vector<const float*> shore_layers_;
  std::vector<FlowField::Bracket> water_at_layer_;
  std::vector<std::int32_t> edge_slot_;
  // Node gradients per layer (NaN where V is unreachable): central differences where V is
  // monotone along the axis, otherwise one-sided towards the lower reachable neighbour, so
  // that across a ridge (paths splitting around an island) a node commits to one side and
  // next to land no difference reaches into it (docs/planners.md).
  std::vector<float> gx_, gy_;
};

// One sampler per vehicle speed of a set of value functions, made when first asked for.
class ValueSamplers {
 public:
  // `water`: the flow they were solved on (ValueSampler), or none.
  explicit ValueSamplers(const std::vector<ValueFunction>& by_speed, const CurrentSampler* water = nullptr)
      : by_speed_(by_speed), water_(water) {}
  // std::logic_error when there is no value function of that speed (the request promised one).
  const ValueSampler& at(double speed);

 private:
  const std::vector<ValueFunction>& by_speed_;
  const CurrentSampler* water_;
  std::map<const ValueFunction*, std::unique_ptr<ValueSampler>> made_;
};

}  // namespace tideplan
