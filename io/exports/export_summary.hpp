#pragma once
// export.json: what the report shows besides the figures (docs/artefacts.md, "Exports"): the
// best deployment within the candidate area, the rendezvous plans and their trajectories,
// the rasters written, and the provenance.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "io/exports/export_provenance.hpp"
#include "io/artefacts/maps_artefact.hpp"
#include "io/scenario/scenario.hpp"

namespace tideplan {

// Atomically. Positions are also given in WGS 84 lon/lat.
void write_export_summary(const std::filesystem::path& path, const Scenario& s, const ExportProvenance& prov,
                          const MapsArtefact& maps, const std::vector<std::string>& rasters);

}  // namespace tideplan
