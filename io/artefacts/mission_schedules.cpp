#include "io/artefacts/mission_schedules.hpp"

#include <cmath>
#include <functional>
#include <limits>

#include "io/artefacts/artefact_common.hpp"
#include "io/cf_time.hpp"

namespace tideplan {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A double variable per schedule or per (schedule, stop), missing values NaN.
struct Field {
  const char* name;
  const char* long_name;
  const char* units;  // kArtefactTimeUnits for times
  bool per_stop;
  std::function<double(const MissionSchedule&, const MissionStop&)> get;
  std::function<void(MissionSchedule&, MissionStop&, double)> set;
};

// Infinite window ends (no window) are stored as missing.
double finite(double v) { return std::isfinite(v) ? v : kNaN; }

const std::vector<Field>& fields() {
  using S = MissionSchedule;
  using P = MissionStop;
  static const std::vector<Field> f{
      {"mission_status", "outcome of the schedule: 0 reached (recovered inside its window), 1 unreachable, 2 lost", "",
       false, [](const S& s, const P&) { return double(static_cast<int>(s.status)); },
       [](S& s, P&, double v) { s.status = static_cast<TrajectoryStatus>(static_cast<int>(v)); }},
      {"mission_launch", "launch time", kArtefactTimeUnits, false, [](const S& s, const P&) { return s.launch; },
       [](S& s, P&, double v) { s.launch = v; }},
      {"mission_end", "end of the mission: recovered", kArtefactTimeUnits, false,
       [](const S& s, const P&) { return s.end; }, [](S& s, P&, double v) { s.end = v; }},
      {"mission_launch_x", "launch x", "m", false, [](const S& s, const P&) { return s.launch_x_m; },
       [](S& s, P&, double v) { s.launch_x_m = v; }},
      {"mission_launch_y", "launch y", "m", false, [](const S& s, const P&) { return s.launch_y_m; },
       [](S& s, P&, double v) { s.launch_y_m = v; }},
      {"mission_expected_time", "V of the first stage at the launch: the planned total (optimal only)", "s", false,
       [](const S& s, const P&) { return s.expected_s; }, [](S& s, P&, double v) { s.expected_s = v; }},
      {"stop_x", "centre x of the stop", "m", true, [](const S&, const P& p) { return p.x_m; },
       [](S&, P& p, double v) { p.x_m = v; }},
      {"stop_y", "centre y of the stop", "m", true, [](const S&, const P& p) { return p.y_m; },
       [](S&, P& p, double v) { p.y_m = v; }},
      {"stop_radius", "radius of the stop's disc", "m", true, [](const S&, const P& p) { return p.radius_m; },
       [](S&, P& p, double v) { p.radius_m = v; }},
      {"stop_survey", "survey duration at the stop (0 at the recovery area)", "s", true,
       [](const S&, const P& p) { return p.survey_s; }, [](S&, P& p, double v) { p.survey_s = v; }},
      {"stop_window_start", "start of the stop's arrival window (missing: none)", kArtefactTimeUnits, true,
       [](const S&, const P& p) { return finite(p.window_start); },
       [](S&, P& p, double v) { p.window_start = std::isnan(v) ? -INFINITY : v; }},
      {"stop_window_end", "end of the stop's arrival window (missing: none)", kArtefactTimeUnits, true,
       [](const S&, const P& p) { return finite(p.window_end); },
       [](S&, P& p, double v) { p.window_end = std::isnan(v) ? INFINITY : v; }},
      {"stop_arrival", "arrival on the stop's disc", kArtefactTimeUnits, true,
       [](const S&, const P& p) { return p.arrival; }, [](S&, P& p, double v) { p.arrival = v; }},
      {"stop_survey_start", "start of the survey (at the recovery area: recovery, after any wait)", kArtefactTimeUnits,
       true, [](const S&, const P& p) { return p.survey_start; }, [](S&, P& p, double v) { p.survey_start = v; }},
      {"stop_survey_end", "end of the survey", kArtefactTimeUnits, true, [](const S&, const P& p) { return p.survey_end; },
       [](S&, P& p, double v) { p.survey_end = v; }},
      {"stop_leg_length", "length over ground of the leg onto the stop", "m", true,
       [](const S&, const P& p) { return p.leg_length_m; }, [](S&, P& p, double v) { p.leg_length_m = v; }},
  };
  return f;
}

}  // namespace

void define_mission_schedules(NcFile& nc, const MissionProducts& m) {
  const std::size_t ns = m.schedules.size();
  const std::size_t nstop = ns ? m.schedules.front().stops.size() : 0;
  if (ns == 0 || nstop == 0) {
    nc.put_att("", "mission", "no plan: no launch can complete the mission");
    return;
  }
  nc.put_att("", "mission", "planned");
  std::vector<std::string> schedules, stops;
  for (const MissionSchedule& s : m.schedules) schedules.push_back(s.name);
  for (const MissionStop& p : m.schedules.front().stops) stops.push_back(p.name);
  nc.define_dim("mission_schedule", ns);
  nc.define_dim("mission_stop", nstop);
  nc.define_dim("mission_schedule_name_length", max_name(schedules));
  nc.define_dim("mission_stop_name_length", max_name(stops));
  nc.define_var("mission_schedule_name", NC_CHAR, {"mission_schedule", "mission_schedule_name_length"});
  nc.put_att("mission_schedule_name", "long_name", "optimal (one value function over the stages) or greedy (each leg as early as possible)");
  nc.define_var("mission_stop_name", NC_CHAR, {"mission_stop", "mission_stop_name_length"});
  nc.put_att("mission_stop_name", "long_name", "survey site, in visiting order, then the recovery area");
  for (const Field& f : fields()) {
    if (f.per_stop) nc.define_var(f.name, NC_DOUBLE, {"mission_schedule", "mission_stop"});
    else nc.define_var(f.name, NC_DOUBLE, {"mission_schedule"});
    nc.put_att(f.name, "long_name", f.long_name);
    if (*f.units) nc.put_att(f.name, "units", f.units);
    if (f.units == std::string(kArtefactTimeUnits)) nc.put_att(f.name, "calendar", "standard");
    nc.put_att_typed(f.name, "_FillValue", NC_DOUBLE, {kNaN});
  }
  if (!m.by_launch_time.empty()) {
    nc.define_dim("comparison", m.by_launch_time.size());
    const std::vector<std::string> c{"comparison"};
    nc.define_var("comparison_launch", NC_DOUBLE, c);
    nc.put_att("comparison_launch", "long_name", "launch time from the chosen launch point");
    nc.put_att("comparison_launch", "units", kArtefactTimeUnits);
    nc.put_att("comparison_launch", "calendar", "standard");
    for (const auto& [var, what] : {std::pair<const char*, const char*>{"comparison_optimal_total", "optimal"},
                                    {"comparison_greedy_total", "greedy"}}) {
      nc.define_var(var, NC_DOUBLE, c);
      nc.put_att(var, "long_name", std::string("total mission time of the ") + what +
                                       " schedule from this launch time (missing: it misses a window)");
      nc.put_att(var, "units", "s");
      nc.put_att_typed(var, "_FillValue", NC_DOUBLE, {kNaN});
    }
  }
  nc.end_definitions();
  put_text(nc, "mission_schedule_name", schedules, max_name(schedules));
  put_text(nc, "mission_stop_name", stops, max_name(stops));
  nc.check(nc_redef(nc.id()), "re-entering define mode");
}

void write_mission_schedules(NcFile& nc, const MissionProducts& m) {
  if (m.schedules.empty() || m.schedules.front().stops.empty()) return;
  for (const Field& f : fields()) {
    std::vector<double> values;
    for (const MissionSchedule& s : m.schedules) {
      if (!f.per_stop) values.push_back(f.get(s, s.stops.front()));
      else
        for (const MissionStop& p : s.stops) values.push_back(f.get(s, p));
    }
    nc.write(f.name, values.data());
  }
  if (m.by_launch_time.empty()) return;
  std::vector<double> launch, optimal, greedy;
  for (const LaunchComparison& c : m.by_launch_time)
    launch.push_back(c.launch), optimal.push_back(c.optimal_s), greedy.push_back(c.greedy_s);
  nc.write("comparison_launch", launch.data());
  nc.write("comparison_optimal_total", optimal.data());
  nc.write("comparison_greedy_total", greedy.data());
}

std::optional<MissionProducts> read_mission_schedules(const NcFile& nc) {
  if (!nc.text_att("", "mission")) return std::nullopt;
  MissionProducts m;
  if (!nc.has_var("mission_schedule_name")) return m;
  const auto schedules = get_text(nc, "mission_schedule_name");
  const auto stops = get_text(nc, "mission_stop_name");
  m.schedules.resize(schedules.size());
  for (std::size_t k = 0; k < schedules.size(); ++k) {
    m.schedules[k].name = schedules[k];
    m.schedules[k].stops.resize(stops.size());
    for (std::size_t q = 0; q < stops.size(); ++q) m.schedules[k].stops[q].name = stops[q];
  }
  for (const Field& f : fields()) {
    const std::vector<double> values = nc.read_doubles(f.name);
    const std::size_t per = f.per_stop ? stops.size() : 1;
    if (values.size() != schedules.size() * per) nc.fail("variable '" + std::string(f.name) + "' has the wrong shape");
    for (std::size_t k = 0; k < schedules.size(); ++k)
      for (std::size_t q = 0; q < per; ++q) f.set(m.schedules[k], m.schedules[k].stops[q], values[k * per + q]);
  }
  if (nc.has_var("comparison_launch")) {
    const auto launch = nc.read_doubles("comparison_launch");
    const auto optimal = nc.read_doubles("comparison_optimal_total"), greedy = nc.read_doubles("comparison_greedy_total");
    if (optimal.size() != launch.size() || greedy.size() != launch.size()) nc.fail("comparison variables differ in length");
    for (std::size_t k = 0; k < launch.size(); ++k) m.by_launch_time.push_back({launch[k], optimal[k], greedy[k]});
  }
  return m;
}

}  // namespace tideplan
