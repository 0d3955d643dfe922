#pragma once
// The GeoPackage layers of a mission (docs/missions.md): mission_sites (the survey and
// recovery discs as polygons, with their survey time and arrival window) and mission_stops
// (per schedule and stop: arrival, wait, survey start and end, whether the window was met).
#include <gdal_priv.h>

#include "core/products/mission_products.hpp"

namespace tideplan {

void write_mission_stops(GDALDataset& ds, OGRSpatialReference& srs, const MissionProducts& m);

}  // namespace tideplan
