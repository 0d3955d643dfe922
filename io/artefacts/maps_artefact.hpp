#pragma once
// maps.nc: the derive stage's products on the solver's grid (deployment maps and the best
// deployment, isochrone rasters, rendezvous maps) and the optimal trajectories
// (docs/artefacts.md, "maps.nc").
#include <filesystem>
#include <string>
#include <vector>

#include "core/products/derived_products.hpp"
#include "io/artefacts/artefact_common.hpp"

namespace tideplan {

using MapsArtefact = DerivedProducts;

void write_maps(const std::filesystem::path& path, const MapsArtefact& a, const Provenance& prov);
MapsArtefact read_maps(const std::filesystem::path& path);
// The GeoTIFF names (<layer>.tif) of the map layers that have one, from the attributes alone;
// empty when the file does not exist yet.
std::vector<std::string> map_layer_raster_names(const std::filesystem::path& path);

}  // namespace tideplan
