#pragma once
// The last few hundred metres to the target, where the current may be stronger than the
// vehicle. There V(t, .) has a cliff: a node from which the current sweeps the vehicle into
// the disc and its neighbour 100 m away, which the current sweeps past it, differ by the wait
// for the tide (180 s against 1337 s on the Sado grid). The best path rides the edge of the
// cone of ground tracks that still reach the disc, right along the cliff, and a foot point's
// interpolated V mixes values from both sides of it: the march's V came out up to 20 % long
// there. No interpolant mends this (docs/solver.md, "On the Sado grid").
//
// So, near the disc, V is also bounded by paths flown in the forecast itself: a heading
// theta(s) = theta0 + rate s through the water, held from the node until the vehicle enters
// the disc (or hands over to a departure layer already marched), integrated by midpoint steps
// of half a cell in the current as the solver reads it (bilinear in space, linear in time), a
// step ending where the water clearance is not positive ending the try. Each try is a path
// the vehicle can fly, so it can only lower V towards the least time, never below it; V takes
// the better of the march and the best try (docs/solver.md, "Flown approaches").
#include <vector>

#include "core/flow/current_sampler.hpp"
#include "core/solver/value_solver.hpp"
#include "core/target.hpp"

namespace tideplan {

struct ApproachOptions {
  double reach_m = SolverSettings{}.approach_reach_m;  // nodes within this of the disc's edge
  double step_cells = 0.5;      // integration step: at most this many cells per step
  int headings = 48;            // first pass: theta0 every 360/headings degrees ...
  double rate_deg_s = 0.1;      // ... with rate 0 and +-this; then a pattern search
  // Only where the current near the disc reaches this fraction of the vehicle's speed: the
  // cliff needs a current that can sweep the vehicle past the disc, and in weaker currents the
  // march is accurate there already (exact cases 1-4).
  double min_current_ratio = 0.8;
  // A try longer than this ends: the approach is the last part of a path, and where the march
  // finds hours to go a flight of hours is no approach (the reference's laws stop at 1 h).
  double max_flight_s = 3600;
  // What a second of flight costs: 1 for minimum time; an energy solve flies its approaches at
  // the top speed and prices them at its rate (core/running_cost.hpp), so that E near the disc
  // is never above the full-speed approach's energy.
  double cost_rate = 1;
};

// The approaches a solve with these settings flies (priced at cost_rate per second of flight):
// the march's, and a path's final approach, which must fly the same ones to follow V.
ApproachOptions flown_approach_options(const SolverSettings& settings, double cost_rate = 1);

// A steering law of the family: heading theta0 + rate s (degrees, degrees per second).
struct ApproachLaw {
  double theta0_deg = 0, rate_deg_s = 0;
  bool known = false;
  // A law whose best cost hands over to a later layer (best_cost's `later`) instead of
  // entering the disc: the layer's time. The law is then flown to it (path_of), and a path
  // goes on from there steered by that layer.
  bool hands_over = false;
  UtcSeconds handover_t = 0;
};

// A departure layer of V already marched (later than the approach's start): a try may hand
// over to it when it reaches its time, its cost then the time flown plus V there.
struct LaterLayer {
  UtcSeconds t;
  const float* value;  // V at the layer's departure; >= `unreachable` where it cannot arrive
  float unreachable;
};

// A point of a flown approach: where the vehicle is at time t and the heading it holds.
struct ApproachPoint {
  UtcSeconds t;
  double x, y, ex, ey;
};

class TargetApproach {
 public:
  // max_speed_mps: the flow's strongest current (FlowField::max_speed_mps), when the caller has it.
  TargetApproach(const FlowField& flow, const TargetDisc& target, double speed_mps, const TargetValue* target_value,
                 const ApproachOptions& options = {}, double max_speed_mps = -1);
  // The path of `law` from (t, x, y) into the disc, a point per integration step and the
  // entry last; false (and `path` unchanged) when it does not arrive within `limit` seconds.
  // A law that hands over is flown to its handover time instead, the point there last (or
  // into the disc, if it enters it on the way: `handed_over`, where given, says which).
  bool path_of(UtcSeconds t, double x, double y, const ApproachLaw& law, double limit,
               std::vector<ApproachPoint>& path, bool* handed_over = nullptr) const;
  double reach_m() const { return opt_.reach_m; }
  const TargetDisc& target() const { return target_; }
  const PlaneGrid& grid() const { return sampler_.flow().grid; }
  // Whether the current within reach of the disc (and a kilometre beyond) comes up to
  // min_current_ratio of the vehicle's speed at some forecast time in [t0, t1].
  bool strong_current(UtcSeconds t0, UtcSeconds t1) const;
  // The nodes (indices into the grid) where approaches are flown.
  const std::vector<std::size_t>& nodes() const { return nodes_; }
  // The best cost (time to the disc plus the disc's value at arrival) of the family from
  // (t, x, y), when it is below `bound`; otherwise `bound`. Arrivals after t + cap do not count.
  // `seeds`: laws to try first (the node's best at the previous time, the march's heading);
  // where one arrives, only the neighbourhood of the best is searched, unless `wide`.
  // The winner, when it beats the bound, is written to `found`; when it hands over, the best
  // law into the disc (if any arrives below the bound) to `into_disc`, its cost to
  // `into_disc_cost` (a path flies both: planners/trajectory.cpp).
  double best_cost(UtcSeconds t, double x, double y, double bound, double cap,
                   const std::vector<ApproachLaw>& seeds = {}, bool wide = true, ApproachLaw* found = nullptr,
                   const std::vector<LaterLayer>& later = {}, ApproachLaw* into_disc = nullptr,
                   double* into_disc_cost = nullptr) const;

 private:
  class Flight;
  struct Try {
    double theta0, rate;
  };
  static constexpr std::size_t kLanes = 4;  // tries flown side by side (best_cost)
  double fly(UtcSeconds t, double x, double y, double theta0, double rate, double limit, double& miss,
             const std::vector<LaterLayer>& later, double& handed, UtcSeconds& handed_t) const;
  double handover_value(const LaterLayer& layer, double x, double y) const;
  CurrentSampler sampler_;
  TargetDisc target_;
  double r_, reach_speed_, step_s_;
  const TargetValue* target_value_;
  ApproachOptions opt_;
  std::vector<std::size_t> nodes_;
  std::vector<float> near_speed_;  // per forecast time: the strongest current near the disc
  // The least value the disc takes at any arrival (0 without a value): the pruning bound's part
  // for it, without which a try of a mission's stage flies on for hours.
  double value_floor_ = 0;
};

}  // namespace tideplan
