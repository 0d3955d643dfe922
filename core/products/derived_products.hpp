#pragma once
// What the derive stage makes from the value functions, and what it is asked for: maps.nc's
// content (io/artefacts/maps_artefact.hpp) and its request (from the scenario,
// io/scenario/derive_request.hpp). Plain data, so that io writes products without knowing
// the planners that make them (docs/architecture.md).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/departure_window.hpp"
#include "core/mission.hpp"
#include "core/grid/plane_grid.hpp"
#include "core/products/deployment.hpp"
#include "core/products/depth_plan.hpp"
#include "core/products/energy_plan.hpp"
#include "core/products/ensemble_products.hpp"
#include "core/products/isochrone_maps.hpp"
#include "core/products/map_layer.hpp"
#include "core/products/mission_products.hpp"
#include "core/products/rendezvous_maps.hpp"
#include "core/products/trajectories.hpp"
#include "core/solver/solver_settings.hpp"
#include "core/target.hpp"

namespace tideplan {

struct FollowerRequest {
  std::string name;
  double speed_mps = 1;
  bool free_departure = false;      // t_r: the departure matching the leader's arrival
  std::optional<PlanePoint> start;  // a chosen start: its trajectory is planned too
};

struct RendezvousRequest {
  std::string name;
  UtcSeconds leader_departure = 0;
  PlanePoint leader_start;
  double leader_speed_mps = 1;
  double band_s = 900;
  std::vector<FollowerRequest> followers;
};

// A multi-stage mission to plan (docs/missions.md), its sites in the plane of the grid.
struct MissionRequest {
  Mission mission;
  std::vector<std::string> site_names;
  std::optional<PlanePoint> launch;  // none: the candidate cell of least total mission time
  bool greedy = false;               // also the greedy schedule (value.nc has its legs)
  double launch_step_s = 600;        // the scenario's departure step: the schedules compared at each
};

// Every speed named here has a value function, every time lies in the departure window and
// every place in the grid (io/scenario/derive_request.cpp checks).
struct DeriveRequest {
  std::string vehicle_name;  // the main vehicle, of the deployment maps
  double speed_mps = 1;
  std::vector<DepartureInterval> allowed;  // empty: the whole window
  std::vector<std::uint8_t> candidate;     // [y][x] cells where deployment is possible; empty: all
  std::vector<UtcSeconds> isochrone_departures;
  double isochrone_step_s = 600;
  std::vector<RendezvousRequest> rendezvous;
  std::optional<MissionRequest> mission;
  // Energy plans (vehicle.cost.energy; value.nc has the least energy): the battery budget, Wh.
  bool energy = false;
  std::optional<double> battery_wh;
  // The settings value.nc was solved with: its paths' final approach flies the approaches V
  // assumes (reach and step; ValueArtefact::settings).
  SolverSettings solved_with;
  int threads = 0;
};

struct DerivedProducts {
  PlaneGrid grid;
  std::string crs_wkt;
  TargetDisc target;
  std::string vehicle_name;
  double speed_mps = 1;  // the main vehicle's, of the deployment maps
  std::vector<DepartureInterval> allowed;
  // The map products on the grid: the deployment maps (t*, time to target, arrival time,
  // velocity gain, path length) and any other described layer.
  std::vector<MapLayer> layers;
  std::size_t reachable_cells = 0;  // cells that can reach the target in the allowed departures
  std::size_t gain_paths_lost = 0;  // of those, cells whose gain path was not integrated to the target
  std::optional<BestDeployment> best;  // within the candidate area; none when no cell reaches
  Isochrones isochrones;               // no departures: no isochrone variables
  std::vector<RendezvousPair> rendezvous;
  // The best deployment's path first ("deployment/<vehicle>"), then the rendezvous vehicles',
  // then a mission's legs ("<schedule>/<n>-<stop>").
  std::vector<NamedTrajectory> trajectories;
  std::optional<MissionProducts> mission;  // with a `mission:` section
  std::optional<EnsembleSummary> ensemble;  // with an `ensemble:` section (its maps are layers)
  std::optional<EnergyPlan> energy;  // with energy plans (their maps are layers, the path a trajectory)
  std::optional<DepthSummary> depth;  // with travel depths (their maps are layers)
  std::optional<DepthByDeparture> depth_by_departure;  // with travel depths

  const MapLayer* layer(const std::string& name) const { return find_layer(layers, name); }
};

}  // namespace tideplan
