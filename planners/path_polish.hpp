#pragma once
// Polishing a path that misses V: its headings through the water, sampled at knots in time and
// linear between them, improved by a pattern search on its cost (the arrival time, or the
// energy of a path steered by the least energy E), each try flown in the forecast current with
// every leg clear of land (path_leg_clear), so each is a path the vehicle can fly and the
// polished one never costs more than the one it started from.
//
// Where V's gradient is no guide (the cliff next to the disc in a current stronger than the
// vehicle, a channel that opens as a flat floods), the steering laws' paths (the feedback law,
// the final approach, the look-ahead) keep the right shape and lose their minutes in its
// details: next to the Sado target at 0.7 m/s a loop 50-60 m too far south cost 118 s
// (docs/planners.md, "Polished paths"). optimal_trajectory and least_energy_path polish where
// these still miss their value function.
#include "core/flow/current_sampler.hpp"
#include "core/products/trajectories.hpp"
#include "core/running_cost.hpp"
#include "core/target.hpp"

namespace tideplan {

struct PolishOptions {
  int max_knots = 40;         // knots at most this many, ...
  double min_knot_s = 60;     // ... at least this far apart
  double first_step_deg = 8;  // the pattern search's first heading step, halved ...
  double last_step_deg = 0.5; // ... down to this
  int sweeps = 4;             // sweeps over the knots at most, per step
  double step_length_m = 0;   // integration step over ground; 0 = half a grid cell
};

// `seed`: a path that reached the target, with its points (the heading through the water at
// each; of a vehicle choosing its speed, also its speed and the cost used so far). `cost`: the
// running cost of the value function it followed (RunningCost::minimum_time(r) for a least
// time). The cheaper of the polished path and the seed, each point's speed the seed's at that
// time, arriving by `deadline`; the seed's expected_time_s kept.
Trajectory polish_path(const Trajectory& seed, const CurrentSampler& current, const TargetDisc& target,
                       const RunningCost& cost, UtcSeconds deadline, const PolishOptions& options = {});

}  // namespace tideplan
