#pragma once
// Waypoints a vehicle team can load, per trajectory: CSV (lat, lon, time, speed: WGS 84
// degrees, UTC ISO 8601, the speed through the water in m/s, with heading and speed over
// ground) and KML (the path and time-stamped waypoints) through OGR's LIBKML driver.
#include <filesystem>

#include "io/artefacts/maps_artefact.hpp"
#include "io/geo/projection.hpp"

namespace tideplan {

// Both atomically; the positions are converted from the maps' CRS to WGS 84 by `projection`.
void write_waypoints_csv(const std::filesystem::path& path, const NamedTrajectory& t, const Projection& projection);
void write_waypoints_kml(const std::filesystem::path& path, const NamedTrajectory& t, const Projection& projection);

}  // namespace tideplan
