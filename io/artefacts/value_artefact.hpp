#pragma once
// value.nc: V(speed, time, y, x), one value function per distinct vehicle speed, at every
// departure time of the window and, for paths still under way, at every departure step after
// it up to the horizon (en route); with a mission, each stage's V(stage, mission_time, y, x) for
// the main vehicle and each greedy leg's; with energy plans, the main vehicle's least energy
// E(time, y, x) (docs/artefacts.md).
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/solver/solver_settings.hpp"
#include "core/target.hpp"
#include "core/value_function.hpp"
#include "io/artefacts/artefact_common.hpp"

namespace tideplan {

struct ValueArtefact {
  std::vector<ValueFunction> by_speed;  // same grid and departures
  TargetDisc target;
  std::string crs_wkt;
  SolverSettings settings;  // of the solve, read back whole (the thread count as the default)
  // A mission's stages, first to last (core/solver/mission_solver.hpp), and the greedy legs to
  // each site (solve_greedy_legs); empty without a mission. The first of each on the launch
  // window, the others on the later stages' departures.
  std::vector<ValueFunction> mission_stages, greedy_legs;
  // The main vehicle's least energy, choosing its speed (vehicle.cost.energy, docs/energy.md),
  // on the same departures and en-route times as by_speed; none without.
  std::optional<ValueFunction> energy;
  // With vehicle.cost.pareto_time_weights: the least cost at each of those time weights
  // (ascending), for the energy plan's time-energy trade-off; same times as `energy`.
  std::vector<ValueFunction> pareto;

  // The value function of a vehicle speed (same_speed); nullptr when value.nc has none.
  const ValueFunction* for_speed(double speed_mps) const { return value_function_for_speed(by_speed, speed_mps); }
};

void write_values(const std::filesystem::path& path, const ValueArtefact& a, const Provenance& prov);
ValueArtefact read_values(const std::filesystem::path& path);

}  // namespace tideplan
