#pragma once
// maps.nc's energy plan (docs/artefacts.md, "maps.nc"): global attributes energy_plan_* with the
// deployment of least energy and the minimum-time plan from the same place
// (core/products/energy_plan.hpp).
#include <optional>

#include "core/products/energy_plan.hpp"
#include "io/netcdf_file.hpp"

namespace tideplan {

void define_energy_plan(NcFile& nc, const EnergyPlan& e);      // in define mode
std::optional<EnergyPlan> read_energy_plan(const NcFile& nc);  // none without energy plans

}  // namespace tideplan
