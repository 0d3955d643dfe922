#pragma once
// The names of the artefacts and exports in a scenario's work folder (docs/artefacts.md), in
// one place: the stages, the runner and the report find each other's files by these.
namespace tideplan::artefacts {

inline constexpr const char* kForecast = "forecast.nc";  // ingest
inline constexpr const char* kFlow = "flow.nc";          // regrid
inline constexpr const char* kValue = "value.nc";        // solve
inline constexpr const char* kMaps = "maps.nc";          // derive
inline constexpr const char* kEnsemble = "ensemble.nc";  // derive, with an ensemble: the robust products
inline constexpr const char* kMembers = "members";       // ensemble: members/NN/{flow,value}.nc
inline constexpr const char* kGeoPackage = "tideplan.gpkg";  // export, and the rasters below
inline constexpr const char* kExportSummary = "export.json";
inline constexpr const char* kQgisProject = "tideplan.qgs";
inline constexpr const char* kWaypointFolder = "waypoints";
inline constexpr const char* kFiguresCheck = "figures/time_to_target.png";  // the last figure written

}  // namespace tideplan::artefacts
