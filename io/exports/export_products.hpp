#pragma once
// What tideplan-export writes, from the artefacts alone (docs/artefacts.md, "Exports"):
// Cloud-Optimized GeoTIFFs with QGIS styles, tideplan.gpkg, waypoint CSV/KML per trajectory,
// export.json and, when the scenario asks, the PNG figures. Nothing here decides: the best
// deployment and every trajectory come from maps.nc.
#include <filesystem>
#include <string>
#include <vector>

#include "core/flow/flow_field.hpp"
#include "io/artefacts/maps_artefact.hpp"
#include "io/artefacts/value_artefact.hpp"
#include "io/scenario/scenario.hpp"

namespace tideplan {

// The GeoTIFFs of a scenario: value.tif (the main vehicle's V), one per map layer with a
// raster title (`layer_rasters`, from maps.nc), value_<vehicle>.tif for each other rendezvous
// vehicle, and two per rendezvous pair.
std::vector<std::string> exported_rasters(const Scenario& s, const std::vector<std::string>& layer_rasters);

void export_products(const Scenario& s, const ValueArtefact& values, const FlowField& flow, const MapsArtefact& maps);

}  // namespace tideplan
