#include "io/scenario/mission_spec.hpp"

#include <set>

#include "io/scenario/scenario_keys.hpp"

namespace tideplan {
namespace {

std::optional<std::pair<UtcSeconds, UtcSeconds>> read_time_window(const ScenarioFile& f, const std::string& key) {
  if (f.is_null(key)) return std::nullopt;
  if (f.list_size(key) != 2) f.fail(key, "a list of two ISO 8601 UTC times [from, to]");
  const UtcSeconds from = f.time(key + "[0]"), to = f.time(key + "[1]");
  if (!(to > from)) f.fail(key + "[1]", "a time after " + format_iso8601(from));
  return std::make_pair(from, to);
}

}  // namespace

void read_mission(const ScenarioFile& f, Scenario& s) {
  MissionSpec& m = s.mission;
  std::set<std::string> names;
  for (std::size_t k = 0; k < f.list_size("mission.sites"); ++k) {
    const std::string key = "mission.sites[" + std::to_string(k) + "]";
    check_keys(f, key, {"name", "lon", "lat", "x_m", "y_m", "radius_m", "survey", "may_wait", "arrive_between"});
    MissionSiteSpec site;
    site.name = f.is_null(key + ".name") ? "site-" + std::to_string(k + 1) : f.text(key + ".name");
    if (!plain_name(site.name)) f.fail(key + ".name", kPlainName);
    if (!names.insert(site.name).second) f.fail(key + ".name", "a name no other site has");
    site.centre = read_place(f, key, true);
    if (f.is_null(key + ".radius_m")) f.fail(key + ".radius_m", "the survey area's radius in metres");
    site.radius_m = f.positive_at_most(key + ".radius_m", kMaxRadiusM, "m");
    if (f.is_null(key + ".survey")) f.fail(key + ".survey", "the survey's duration, such as 40min");
    site.survey_s = f.duration_s(key + ".survey");
    if (!(site.survey_s >= 0)) f.fail(key + ".survey", "a duration of zero or more");
    site.may_wait = !f.is_null(key + ".may_wait") && f.flag(key + ".may_wait");
    site.arrive_between = read_time_window(f, key + ".arrive_between");
    m.sites.push_back(std::move(site));
  }
  m.recovery_between = read_time_window(f, "mission.recovery_between");
  m.wait_for_recovery = f.flag("mission.wait_for_recovery");
  m.compare_greedy = f.flag("mission.compare_greedy");
  if (!f.is_null("mission.launch")) {
    check_keys(f, "mission.launch", {"lon", "lat", "x_m", "y_m"});
    m.launch = read_place(f, "mission.launch", true);
  }
}

}  // namespace tideplan
