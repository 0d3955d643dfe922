#include "io/stages/mission_in_water.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"
#include "io/stages/target_in_water.hpp"

namespace tideplan {
namespace {

ArrivalWindow arrival_window(const Scenario& s, const std::pair<UtcSeconds, UtcSeconds>& w,
                             const DepartureWindow& window, const std::string& key) {
  if (w.first < window.start || w.second > window.horizon_end)
    throw InputError(s.file.string() + ": key '" + key + "': expected times from the departure window's start " +
                     format_iso8601(window.start) + " to its horizon " + format_iso8601(window.horizon_end) +
                     " (window.duration + window.arrival_margin), got " + format_iso8601(w.first) + " to " +
                     format_iso8601(w.second));
  return {w.first, w.second};
}

}  // namespace

Mission mission_in_water(const Scenario& s, const FlowField& flow, const DepartureWindow& window,
                         const TargetDisc& recovery) {
  Mission m;
  const double cell = std::max(flow.grid.dx_m, flow.grid.dy_m);
  for (std::size_t k = 0; k < s.mission.sites.size(); ++k) {
    const MissionSiteSpec& spec = s.mission.sites[k];
    const std::string key = "mission.sites[" + std::to_string(k) + "]";
    SurveySite site;
    site.disc = disc_in_water(s, flow, spec.centre, spec.radius_m, key);
    if (spec.radius_m < cell)
      throw InputError(s.file.string() + ": key '" + key + ".radius_m': expected a radius of at least one grid cell (" +
                       std::to_string(std::lround(cell)) + " m), got " + std::to_string(std::lround(spec.radius_m)) + " m");
    site.survey_s = spec.survey_s;
    site.may_wait = spec.may_wait;
    if (spec.arrive_between) site.arrive = arrival_window(s, *spec.arrive_between, window, key + ".arrive_between");
    m.sites.push_back(site);
  }
  m.recovery = recovery;
  if (s.mission.recovery_between)
    m.recovery_window = arrival_window(s, *s.mission.recovery_between, window, "mission.recovery_between");
  m.wait_for_recovery = s.mission.wait_for_recovery;
  return m;
}

}  // namespace tideplan
