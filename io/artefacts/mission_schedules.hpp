#pragma once
// maps.nc's mission schedules (docs/artefacts.md, "maps.nc"): per schedule (optimal, greedy)
// and stop (each site, then the recovery area) the arrival, survey start and end and the leg's
// length, with the stops' places and windows; per schedule its launch, end and outcome; and
// the comparison of the two schedules' totals at every launch time (dimension `comparison`).
#include <optional>

#include "core/products/mission_products.hpp"
#include "io/netcdf_file.hpp"

namespace tideplan {

// In define mode; writes the name variables (leaving define mode and re-entering it).
void define_mission_schedules(NcFile& nc, const MissionProducts& m);
// After end_definitions().
void write_mission_schedules(NcFile& nc, const MissionProducts& m);
// None when the file has no mission.
std::optional<MissionProducts> read_mission_schedules(const NcFile& nc);

}  // namespace tideplan
