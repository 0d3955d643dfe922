#pragma once
// maps.nc's ensemble summary (docs/artefacts.md, "maps.nc"): the central best deployment's
// time to target in each member (dimension `member`), steered by the member's own value
// function and flown by the plan's headings, and per rendezvous follower the arrival
// mismatch in each member.
#include <optional>

#include "core/products/ensemble_products.hpp"
#include "io/netcdf_file.hpp"

namespace tideplan {

void define_ensemble_summary(NcFile& nc, const EnsembleSummary& e);  // in define mode
void write_ensemble_summary(NcFile& nc, const EnsembleSummary& e);   // after end_definitions()
std::optional<EnsembleSummary> read_ensemble_summary(const NcFile& nc);  // none without an ensemble

}  // namespace tideplan
