#pragma once
// Rendezvous at the target (docs/planners.md). Vehicle 1, the leader, leaves x1 at t1 and
// arrives at A1 = t1 + V1(t1, x1). For a follower with its own speed's value function Vf:
// - same departure: the arrival mismatch Vf(t1, x) - V1 of leaving with the leader; its zero
//   level set is where the follower arrives with the leader, and the band |mismatch| <= eps
//   is where it arrives within eps of it;
// - free departure: t_r(x) = the departure whose arrival t + Vf(t, x) matches A1 (refined
//   between layers, the earliest of equals), with the residual mismatch where none matches.
#include <cstdint>
#include <optional>
#include <vector>

#include "core/products/rendezvous_maps.hpp"
#include "planners/departure_choice.hpp"
#include "planners/value_sampler.hpp"

namespace tideplan {

struct RendezvousLeader {
  UtcSeconds departure = 0;
  double x_m = 0, y_m = 0;
};

// The leader's least time V1, nullopt when it cannot reach the target.
std::optional<double> leader_time_to_target(const ValueSampler& leader, const RendezvousLeader& l);

RendezvousMaps rendezvous_maps(const ValueSampler& follower, const DepartureChoice& choice,
                               UtcSeconds leader_departure, UtcSeconds leader_arrival, double band_s);

// t_r at any point (V interpolated in space at every layer), for chosen starts.
MatchedDeparture rendezvous_departure_at(const ValueSampler& follower, const DepartureChoice& choice,
                                         double x_m, double y_m, UtcSeconds leader_arrival);

}  // namespace tideplan
