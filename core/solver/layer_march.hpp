#pragma once
// One value function's backward march from the horizon to the window start, a step at a time:
// the time-dependent back end's loop (semi_lagrangian_solver.cpp), held as an object so that
// several marches can step in lockstep and exchange values between steps. The travel-depth
// solve (depth_solver.cpp) marches a value function per depth and lets each switch to another
// depth after every step; one march alone is solve_value_function's.
#include <cstdint>
#include <vector>

#include "core/departure_window.hpp"
#include "core/flow/flow_field.hpp"
#include "core/running_cost.hpp"
#include "core/solver/semi_lagrangian_step.hpp"
#include "core/solver/solver_settings.hpp"
#include "core/solver/target_approach.hpp"
#include "core/solver/value_solver.hpp"
#include "core/target.hpp"
#include "core/value_function.hpp"

namespace tideplan {

// Internal times from the horizon back to the window start (descending). Inside the window the
// step divides the departure step; past the last departure it runs on at the same step from it,
// with only the last step before the horizon shorter. Every departure's paths then take the
// same sequence of steps until they reach the horizon, so in a steady current V is the same at
// every departure that arrives in time.
std::vector<UtcSeconds> internal_times(const DepartureWindow& window, double dt_target);

// What every march of a solve shares.
struct MarchPlan {
  TargetDisc target;
  RunningCost cost;
  DepartureWindow window;
  SolverSettings settings;
  TargetValue target_value;      // empty: V = 0 on the disc
  std::vector<UtcSeconds> times;  // internal_times: horizon first
  double unreachable = 0;        // M, in cost units
  double vmax_mps = 0;           // strongest current of all the marches' flows: the step length
  // Cliff cells next to the disc (Step::cliff_zone_m2): the finer grid's march there
  // (target_refinement.hpp) only; the main grid at 100 m came out worse with them (docs/solver.md).
  bool cliff_cells = false;
};

// The plan of a solve with the forecast `flow` (or several with the same grid and times, whose
// strongest current is vmax_mps): checks the inputs (check_march_inputs) and sets M and the
// internal times.
MarchPlan march_plan(const FlowField& flow, const TargetDisc& target, const RunningCost& cost,
                     const DepartureWindow& window, const SolverSettings& settings, const TargetValue& target_value,
                     double vmax_mps);

// Throws InputError for inputs no march can take (a grid under 2 x 2, a window outside the
// forecast, a target outside the grid, a cost that needs what the plan lacks).
void check_march_inputs(const FlowField& flow, const MarchPlan& plan);

class LayerMarch {
 public:
  // At the horizon (times[0]); `flow` must outlive the march.
  LayerMarch(const FlowField& flow, const MarchPlan& plan);
  int steps() const { return static_cast<int>(plan_.times.size()) - 1; }
  // Step k: V(times[k + 1]) from V(times[k]) into the working layers now() and edge_now().
  void step(int k);
  // Whether node p lies inside the target disc (now() holds kInTarget there).
  bool in_target(std::size_t p) const { return in_target_[p]; }
  // V(times[k + 1]) as step(k) left it, before finish(k): another march may lower it.
  std::vector<float>& now() { return now_; }
  std::vector<float>& edge_now() { return edge_now_; }
  // V(times[k]) and its shore points, which step(k) read.
  const std::vector<float>& later() const { return later_; }
  const std::vector<float>& edge_later() const { return edge_later_; }
  // The water clearance at times[k + 1] during step k.
  const std::vector<float>& clearance_now() const { return clearance_now_; }
  // Between step(k) and finish(k): a Step (core/solver/semi_lagrangian_step.hpp) whose
  // sample_later reads `values` and `edge_values` as V at times[k + 1] in this march's flow
  // (its obstacles, its disc), for sampling V there.
  semi_lagrangian::Step sampler(int k, const float* values, const float* edge_values) const;
  // Makes step k's values the march's V at times[k + 1], keeping them when that is a departure,
  // and keeping V at the en-route times in [times[k + 1], times[k]).
  void finish(int k);
  // The value function, after the last step.
  ValueFunction take();
  double cap_at(UtcSeconds t) const;
  double tolerance() const { return kTolerance; }
  int steady_sweeps() const { return steady_sweeps_; }  // of a hold_last terminal layer

 private:
  void publish_if_kept(UtcSeconds t0, UtcSeconds t1);
  void publish_into(std::size_t k, UtcSeconds t, UtcSeconds t0, UtcSeconds t1);
  bool is_departure(UtcSeconds t) const;

  // Float rounding of values of order 1e4 s is ~1e-3 s; anything this close to the time left
  // is "cannot make it".
  static constexpr double kTolerance = 0.5;
  const FlowField& flow_;
  const MarchPlan& plan_;
  const PlaneGrid& g_;
  std::size_t n_, edges_;
  bool valued_target_, choosing_speed_, capped_;
  double r_, c_top_, vmax_;
  int threads_;
  ValueFunction out_;
  std::vector<std::uint8_t> in_target_;
  std::vector<float> later_, now_, edge_later_, edge_now_;
  std::vector<float> u0_, v0_, uh_, vh_, clearance_now_, clearance_later_;
  std::vector<float> heading_x_, heading_y_;
  std::vector<std::uint8_t> near_obstacle_, may_reach_, reachable_, shore_;
  std::vector<std::uint8_t> node_speed_, edge_speed_;
  TargetApproach approach_;
  bool approaches_;
  std::vector<ApproachLaw> approach_laws_;
  UtcSeconds last_approach_;
  int next_departure_, next_en_route_;
  int steady_sweeps_ = 0;
};

}  // namespace tideplan
