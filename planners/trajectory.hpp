#pragma once
// Optimal trajectories: from a departure (t0, x0), integrate dx/dt = v(t, x) + u*(t, x) with
// u* = -r grad V / |grad V| by fourth-order Runge-Kutta until the target disc is reached.
// Near land a step whose leg would cross an obstacle node is replaced by the solver's own
// dynamic-programming step (the best heading whose leg is clear), so a path never cuts a
// corner through land; where the path so found misses V, the look-ahead path
// (planners/lookahead_path.hpp) is flown too and the quicker kept, and where that still misses
// V, it is polished (planners/path_polish.hpp; docs/planners.md).
#include <limits>
#include <string>
#include <vector>

#include "core/products/trajectories.hpp"
#include "core/target.hpp"
#include "core/flow/current_sampler.hpp"
#include "core/solver/target_approach.hpp"
#include "planners/value_sampler.hpp"

namespace tideplan {


struct TrajectoryOptions {
  // Distance a step may move the vehicle over ground; 0 = half a grid cell.
  double step_length_m = 0;
  bool record_points = true;
  // The midpoint rule (two evaluations of the feedback law a step) instead of RK4 (four).
  bool midpoint = false;
  // Where the path first comes within the approach's reach of the disc, the best flown
  // approach from there (core/solver/target_approach.hpp, the solver's own bound on V there)
  // is tried too, and the quicker of it and the feedback law's way in is kept: next to the
  // disc, in a current as strong as the vehicle, V's gradient is no guide across its cliff.
  const TargetApproach* final_approach = nullptr;
  // > 0: stop after this long under way (status lost, the last point where it stopped), for a
  // caller that flies a path in pieces (planners/depth_trajectory.hpp, a depth decision after each).
  double max_duration_s = 0;
  // > 0: the speed through the water to fly at instead of the value function's (a vehicle
  // choosing its speed: the energy paths fly E's feedback law at the speed they chose).
  double speed_mps = 0;
  // Where the path misses V (not arriving, or late by more than half a per cent), the
  // look-ahead path (planners/lookahead_path.hpp) is flown too and the quicker kept.
  bool lookahead = true;
  // Where even the quickest of these misses V so, it is polished (planners/path_polish.hpp).
  bool polish = true;
};

Trajectory optimal_trajectory(const ValueSampler& value, const CurrentSampler& current,
                              const TargetDisc& target, UtcSeconds t0, double x0_m, double y0_m,
                              const TrajectoryOptions& options = {});

// Whether a path (least-time or energy) may fly the leg from (x, y) at t0 to (xf, yf) at t1: no
// point of it blocked at the time the vehicle passes; but where the water under the vehicle
// has just become an obstacle (a flat drying as the tide falls while the path runs a little
// behind its value function's schedule), it may leave: then only its end must be clear.
// start: the clearance at (t0, x, y) when the caller has it (NaN: not known); end, where given,
// receives the clearance at (t1, xf, yf) of a leg that may be flown: a path's next start.
bool path_leg_clear(const CurrentSampler& current, UtcSeconds t0, UtcSeconds t1, double x, double y, double xf,
                    double yf, double start = std::numeric_limits<double>::quiet_NaN(), double* end = nullptr);

// The final approach of a path (TrajectoryOptions::final_approach; the energy paths too): where
// the path first comes within the approach's reach, the best flown law from that state, and the
// path's state there (its first `points` points kept, `path_length_m` travelled).
struct FinalApproachStart {
  bool found = false;
  UtcSeconds t = 0;
  double x = 0, y = 0, cost = 0, path_length_m = 0;
  std::size_t points = 0;
  ApproachLaw law;
  // Where `law` hands over: the best law into the disc beside it (not known: none) and its cost.
  ApproachLaw into_disc;
  double into_disc_cost = 0;
};
// The best law from (t, x, y) when it costs less than `budget` (not found otherwise); `later`:
// the value function's layers a law may hand over to, as in the solver (none: into the disc).
FinalApproachStart try_final_approach(const TargetApproach& approach, UtcSeconds t, double x, double y, double budget,
                                      std::size_t points, double path_length_m,
                                      const std::vector<LaterLayer>& later = {});
// The tail of `tr` from the start replaced by the flown law, a point per step with its heading and
// speed over ground: the path reaching the disc at its last point (reached, status reached) or,
// for a law that hands over, at its handover point (handed_over, status lost until the caller
// goes on from `end`); `tr` unchanged when the law does not arrive (failed).
enum class ApproachFlight { failed, reached, handed_over };
ApproachFlight fly_final_approach(const TargetApproach& approach, const FinalApproachStart& start, Trajectory& tr,
                                  bool record_points = true, ApproachPoint* end = nullptr);

}  // namespace tideplan
