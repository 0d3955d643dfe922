#pragma once
// maps.nc: the derive stage's products on the solver's grid (deployment maps and the best
// deployment, isochrone rasters, rendezvous maps) and the optimal trajectories
// (docs/artefacts.md, "maps.nc").
#include <filesystem>

#include "core/products/derived_products.hpp"
#include "io/artefacts/artefact_common.hpp"

namespace tideplan {

using MapsArtefact = DerivedProducts;

void write_maps(const std::filesystem::path& path, const MapsArtefact& a, const Provenance& prov);
MapsArtefact read_maps(const std::filesystem::path& path);

}  // namespace tideplan
