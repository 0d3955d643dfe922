#pragma once
// The path of least energy (docs/energy.md): from a departure (t0, x0), the vehicle chooses a
// speed, holds it for five minutes flying E's feedback law (the optimal heading at any speed,
// -grad E / |grad E|; planners/trajectory.hpp, land checks included), and chooses again. The
// speed minimises the Hamiltonian c(s) - s |grad E| (the HJB's minimum over s for that heading);
// where E gives no gradient, it is the speed of the solver's own update along the path, the least
// c(s) dt + E(t + dt, foot) over the headings round E's descent and every candidate speed. Where
// a step enters the disc it is timed and costed exactly for the local current; where the feedback
// law cannot go on, that update's step is taken (all headings where none near the descent has a
// clear leg). Points carry the speed through the water and the energy used so far: the speed
// schedule a vehicle can follow.
//
// Where the least energy is the full-speed minimum-time plan's, or close to it (E = c(s_max) V,
// which bounds E from above), the path of least time at full speed, steered by V, is the better
// guide: along a bank E's differences over a cell are partly its interpolation's, and the
// feedback law on E crept along the shore, using 1-3 % more than E where V's path from the same
// place arrives within 0.2 % of V. So that path is flown too, when given, and of the two the one
// that uses less is kept (both are paths the vehicle can fly). Where both use more than E by
// over half a per cent, the look-ahead path on E (planners/lookahead_path.hpp: the solver's
// update over heading and speed on a receding horizon) is flown too, and kept where cheaper.
#include "core/flow/current_sampler.hpp"
#include "core/solver/target_approach.hpp"
#include "core/products/trajectories.hpp"
#include "core/target.hpp"
#include "planners/value_sampler.hpp"

namespace tideplan {

struct EnergyPath {
  Trajectory path;        // expected_time_s: none (the energy's is expected_energy_j)
  double energy_used_j = 0;      // sum of c(s) over the steps flown
  double expected_energy_j = 0;  // E(t0, x0)
};

// The minimum-time value function at the cost's top speed, and its final approach
// (planners/trajectory.hpp), for the full-speed path beside the least-energy one.
struct FullSpeedPlan {
  const ValueSampler& least_time;
  const TargetApproach* final_approach = nullptr;
};

// `energy`: a sampler of a value function that chooses its speed (ValueFunction::chooses_speed).
// `final_approach`: where the path first comes within its reach of the disc, its best law from
// there (at the top speed, priced at the top rate: ApproachOptions::cost_rate, as the solver
// bounds E there) replaces the rest of the path when it uses less (energy_final_approach).
// `full_speed`: the full-speed plan flown beside it (above), the one that uses less kept.
EnergyPath least_energy_path(const ValueSampler& energy, const CurrentSampler& current, const TargetDisc& target,
                             UtcSeconds t0, double x0_m, double y0_m, const TargetApproach* final_approach = nullptr,
                             const FullSpeedPlan* full_speed = nullptr);

// The final approach for the paths of an energy value function: the flown approaches of the solve
// (`solved_with`: value.nc's settings) at the cost's top speed and rate.
TargetApproach energy_final_approach(const FlowField& flow, const TargetDisc& target, const RunningCost& cost,
                                     const SolverSettings& solved_with);

}  // namespace tideplan
