#pragma once
// tideplan.gpkg (docs/artefacts.md, "Exports"), written with OGR in the scenario's CRS:
// trajectories (LineString), trajectory_points (time-stamped, for QGIS's temporal
// controller), isochrones (contour lines of V at a departure time), rendezvous_level_sets
// (lines where the follower arrives with the leader), rendezvous_bands (polygons within eps),
// land (polygons of the obstacle mask at the window start), target and departure points,
// and a mission's sites and stops (io/exports/mission_stops_layer.hpp).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "io/exports/geotiff_writer.hpp"
#include "io/artefacts/maps_artefact.hpp"

namespace tideplan {

struct DeparturePoint {
  std::string name, kind;  // kind: "deployment", "leader", "follower"
  double x_m = 0, y_m = 0;
  UtcSeconds time = 0;
  std::string vehicle;
};

struct VectorProducts {
  PlaneGrid grid;
  std::string crs_wkt;
  TargetDisc target;
  std::string vehicle_name;
  std::vector<NamedTrajectory> trajectories;
  const Isochrones* isochrones = nullptr;
  std::vector<const RendezvousPair*> rendezvous;
  std::vector<DeparturePoint> departures;
  std::vector<std::uint8_t> land;  // [y][x], 1 = obstacle; empty: no land layer
  const MissionProducts* mission = nullptr;  // mission_sites and mission_stops when set
  RasterMetadata provenance;
};

// Atomically (temporary name, then rename).
void write_geopackage(const std::filesystem::path& path, const VectorProducts& v);

}  // namespace tideplan
