#pragma once
// value.nc: V(speed, time, y, x), one value function per distinct vehicle speed, at every
// departure time of the window (docs/artefacts.md).
#include <cmath>
#include <filesystem>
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
  SolverSettings settings;

  // The value function of a vehicle speed (same_speed); nullptr when value.nc has none.
  const ValueFunction* for_speed(double speed_mps) const { return value_function_for_speed(by_speed, speed_mps); }
};

void write_values(const std::filesystem::path& path, const ValueArtefact& a, const Provenance& prov);
ValueArtefact read_values(const std::filesystem::path& path);

}  // namespace tideplan
