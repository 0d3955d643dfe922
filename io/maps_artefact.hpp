#pragma once
// maps.nc: the derive stage's products on the solver's grid (deployment maps, isochrone
// rasters, rendezvous maps) and the optimal trajectories (docs/artefacts.md, "maps.nc").
#include <filesystem>
#include <string>
#include <vector>

#include "core/target.hpp"
#include "io/artefact_common.hpp"
#include "planners/deployment_maps.hpp"
#include "planners/isochrones.hpp"
#include "planners/rendezvous.hpp"
#include "planners/trajectory.hpp"

namespace tideplan {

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

enum class TrajectoryRole { leader = 0, follower = 1 };

struct NamedTrajectory {
  std::string name;  // "plan/vehicle"
  int plan_index = -1;
  TrajectoryRole role = TrajectoryRole::leader;
  double speed_mps = 1;
  double mismatch_s = 0;  // arrival minus the leader's; NaN for the leader or when unknown
  Trajectory path;
};

struct MapsArtefact {
  PlaneGrid grid;
  std::string crs_wkt;
  TargetDisc target;
  double speed_mps = 1;  // the main vehicle's, of the deployment maps
  std::vector<DepartureInterval> allowed;
  DeploymentMaps deployment;
  Isochrones isochrones;  // no departures: no isochrone variables
  std::vector<RendezvousPair> rendezvous;
  std::vector<NamedTrajectory> trajectories;
};

void write_maps(const std::filesystem::path& path, const MapsArtefact& a, const Provenance& prov);
MapsArtefact read_maps(const std::filesystem::path& path);

}  // namespace tideplan
