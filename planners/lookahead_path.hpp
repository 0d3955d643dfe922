#pragma once
// A second way to steer by V: the solver's own dynamic-programming step, on a receding
// horizon. At each decision the vehicle takes the heading (and, choosing its speed, the speed)
// whose leg, held for `lookahead_s` in the forecast current, leads to the least
// c(s) lookahead_s + V(t + lookahead_s, end) (or into the disc sooner), and flies it for
// `redecide_s` before deciding again; c(s) the running cost per second (1 for minimum time).
//
// Where V's gradient is no guide (next to the disc, where a current as strong as the vehicle
// leaves a narrow cone of ground tracks into it, and along the flats), the feedback law's
// path can miss by minutes what V promises; V differences over a leg of two solver steps are
// the ones the solver itself compared. optimal_trajectory flies this path where its feedback
// path misses V and keeps the quicker, least_energy_path where its paths miss E and keeps the
// cheaper (docs/planners.md, "Look-ahead paths").
#include "core/flow/current_sampler.hpp"
#include "core/products/trajectories.hpp"
#include "core/running_cost.hpp"
#include "core/target.hpp"
#include "planners/value_sampler.hpp"

namespace tideplan {

// The horizons optimal_trajectory and least_energy_path fly the look-ahead path with, in turn,
// each only while the path kept so far still misses its value function, the quickest (cheapest)
// kept: next to the target the best horizon varies from path to path (docs/planners.md,
// "Look-ahead paths"; on the Sado job 200 s alone, 800 s alone, and 600 s or 1200 s beside them
// did worse or no better, 2026-12-25). The first is LookaheadOptions' own.
inline constexpr double kLookaheadHorizons_s[] = {400, 200, 800};

struct LookaheadOptions {
  // Sado (100 m cells, 200 s solver steps), 0.7 m/s, the reference test's samples within 1 %
  // of V as the only path: 400 s ahead 90.8 %, 200 s 86.0 %, 600 s 86.0 %, 800 s 76.3 %;
  // re-deciding every 100 s 90.8 %, 50 s 88.6 %, 150 s 90.8 %; 96 headings 90.8 %, 48 88.2 %.
  double lookahead_s = kLookaheadHorizons_s[0];  // at least redecide_s
  double redecide_s = 100;  // at least 1 s
  int headings = 96;
  double step_length_m = 0;  // integration step over ground; 0 = half a grid cell
  bool record_points = true;
};

// `cost`: the speeds the vehicle may choose and their rates, as V was solved with
// (RunningCost::minimum_time(r) for a least-time V). Of a cost other than time, the points
// carry the speed through the water and the cost used so far (energy_used_j), and
// expected_time_s holds V(t0, x0) in the cost's unit (J for energy). The path is lost when it
// has not arrived after limit_s.
Trajectory lookahead_path(const ValueSampler& value, const CurrentSampler& current, const TargetDisc& target,
                          UtcSeconds t0, double x0, double y0, const RunningCost& cost, double limit_s,
                          const LookaheadOptions& options = {});

}  // namespace tideplan
