#pragma once
// maps.nc's travel-depth summary (docs/artefacts.md, "maps.nc"): global attributes depth_* with
// what choosing the depth saves (core/products/depth_plan.hpp).
#include <optional>

#include "core/products/depth_plan.hpp"
#include "io/netcdf_file.hpp"

namespace tideplan {

void define_depth_summary(NcFile& nc, const DepthSummary& d);      // in define mode
std::optional<DepthSummary> read_depth_summary(const NcFile& nc);  // none without travel depths

}  // namespace tideplan
