#pragma once
// Polishing a path that misses V: its headings through the water, sampled at knots in time and
// linear between them, improved by a pattern search on the arrival time, each try flown in the
// forecast current with every leg clear of land (path_leg_clear), so each is a path the vehicle
// can fly and the polished one is never later than the one it started from.
//
// Where V's gradient is no guide (the cliff next to the disc in a current stronger than the
// vehicle, a channel that opens as a flat floods), the steering laws' paths (the feedback law,
// the final approach, the look-ahead) keep the right shape and lose their minutes in its
// details: next to the Sado target at 0.7 m/s a loop 50-60 m too far south cost 118 s
// (docs/planners.md, "Polished paths"). optimal_trajectory polishes where these still miss V.
#include "core/flow/current_sampler.hpp"
#include "core/products/trajectories.hpp"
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

// `seed`: a path that reached the target, with its points (heading through the water at each).
// The quicker of the polished path and the seed, flown at `speed_mps` through the water; the
// seed's expected_time_s kept.
Trajectory polish_path(const Trajectory& seed, const CurrentSampler& current, const TargetDisc& target,
                       double speed_mps, const PolishOptions& options = {});

}  // namespace tideplan
