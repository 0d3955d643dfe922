#pragma once
// ensemble.nc: V's statistics over the ensemble's members at every departure and cell, for the
// main vehicle (docs/artefacts.md, "ensemble.nc"). Written by tideplan-derive with an ensemble.
#include <filesystem>

#include "core/products/ensemble_products.hpp"
#include "io/artefacts/artefact_common.hpp"

namespace tideplan {

// Atomically (temporary name, then rename).
void write_ensemble(const std::filesystem::path& path, const EnsembleValueStatistics& s, const std::string& crs_wkt,
                    const Provenance& prov);
EnsembleValueStatistics read_ensemble(const std::filesystem::path& path);

}  // namespace tideplan
