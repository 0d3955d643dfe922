#pragma once
// Rendezvous maps as products (docs/planners.md): per leader-follower pair, the same-departure
// mismatch and band and the free departure t_r with its residual (planners/rendezvous.hpp).
#include <cstdint>
#include <string>
#include <vector>

#include "core/clock.hpp"

namespace tideplan {

struct RendezvousMaps {
  UtcSeconds leader_departure = 0, leader_arrival = 0;
  double band_s = 0;
  // [y][x]; NaN where the follower cannot reach the target.
  std::vector<float> same_departure_mismatch_s;  // Vf(t1, x) - V1
  std::vector<std::uint8_t> band;                // 1 where |mismatch| <= band_s, else 0
  std::vector<double> free_departure;            // t_r(x)
  std::vector<float> free_residual_s;            // t_r + Vf(t_r, x) - A1
  std::vector<std::uint8_t> free_feasible;       // 1 where |residual| <= band_s, else 0
};

// One leader-follower pair of a rendezvous plan.
struct RendezvousPair {
  std::string plan, follower;
  int plan_index = 0;
  bool free_departure = false;  // the follower's mode in the scenario (both maps are written)
  double leader_speed_mps = 1, follower_speed_mps = 1;
  double leader_x_m = 0, leader_y_m = 0;
  bool leader_reachable = false;  // false: the maps are all missing
  RendezvousMaps maps;
};

}  // namespace tideplan
