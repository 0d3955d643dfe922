#pragma once
// The ensemble's products (docs/ensembles.md): V's statistics over the members at every
// departure and cell, the robust deployment maps (the departure minimising a statistic of V
// over the members), where the central plan is fragile, the central best deployment flown in
// each member's currents, and the rendezvous odds.
#include <vector>

#include "core/flow/flow_field.hpp"
#include "core/products/derived_products.hpp"
#include "core/products/ensemble_products.hpp"
#include "core/value_function.hpp"

namespace tideplan {

// One member: its value functions (the central run's speeds and departures) and currents.
struct EnsembleMember {
  const std::vector<ValueFunction>* by_speed = nullptr;
  const FlowField* flow = nullptr;
};

// Statistics over the members' value functions of one speed (same grid and departures).
EnsembleValueStatistics value_statistics(const std::vector<const ValueFunction*>& members,
                                         std::optional<UtcSeconds> deadline);

// The statistic's values [departure][y][x] (NaN where it cannot arrive).
const std::vector<float>& statistic_values(const EnsembleValueStatistics& s, MemberStatistic statistic);

// Adds the robust layers and the ensemble summary to `out`, which derive_products made from
// the central forecast (its deployment maps, best deployment and rendezvous trajectories),
// and returns the statistics for ensemble.nc.
EnsembleValueStatistics derive_ensemble_products(const DeriveRequest& request, const ValueFunction& central,
                                                 const TargetDisc& target, const std::vector<EnsembleMember>& members,
                                                 MemberStatistic statistic, std::optional<UtcSeconds> deadline,
                                                 DerivedProducts& out);

// The central plan's headings flown from its start in another forecast's currents: each step
// takes the plan's heading at that time (from its points), and after the plan's arrival time
// the vehicle heads straight for the target's centre. The time to the target, or NaN when it
// runs aground or has not arrived by `horizon_end`.
double fly_plan_headings(const Trajectory& plan, const FlowField& flow, const TargetDisc& target, double speed_mps,
                         UtcSeconds horizon_end);

}  // namespace tideplan
