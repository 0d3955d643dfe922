#include "io/scenario/scenario.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.hpp"
#include "core/value_function.hpp"
#include "io/geo/projection.hpp"
#include "io/readers/model_layouts.hpp"
#include "io/scenario/ensemble_spec.hpp"
#include "io/scenario/depth_spec.hpp"
#include "io/scenario/energy_spec.hpp"
#include "io/scenario/mission_spec.hpp"
#include "io/scenario/scenario_keys.hpp"

namespace fs = std::filesystem;

namespace tideplan {
namespace {


// "122 kB", "3.8 MB", "1.2 GiB": sizes a person reads at a glance.
std::string size_text(double bytes) {
  char buf[32];
  if (bytes >= 1073741824.0) std::snprintf(buf, sizeof buf, "%.1f GiB", bytes / 1073741824.0);
  else if (bytes >= 1e6) std::snprintf(buf, sizeof buf, "%.1f MB", bytes / 1e6);
  else std::snprintf(buf, sizeof buf, "%.0f kB", std::ceil(bytes / 1e3));
  return buf;
}

double physical_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && size > 0 ? double(pages) * double(size) : 8e9;
}

void read_forecast(const ScenarioFile& f, Scenario& s) {
  s.forecast.path = f.path_text("forecast.path");
  s.forecast.layout = f.choice("forecast.layout", model_layout_names());
  for (const std::string& k : f.map_keys("forecast.variables"))
    s.forecast.variables[k] = f.text("forecast.variables." + k);
  s.forecast.current_layer = f.text("forecast.current_layer");
  const std::string& layer = s.forecast.current_layer;
  if (layer != "surface" && layer != "depth_average" && !parse_depth_m(layer))
    f.fail("forecast.current_layer", "surface, depth_average or a depth such as 5m");
  s.forecast.crs = f.text("forecast.crs");
  if (!s.forecast.crs.empty()) {
    try {
      Projection check(s.forecast.crs);
    } catch (const InputError&) {
      f.fail("forecast.crs", "the projected CRS of the model's x/y, such as EPSG:28992 ('" +
                                 s.forecast.crs.substr(0, 60) + "' is not one GDAL knows)");
    }
  }
  auto& syn = s.forecast.synthetic;
  syn.enabled = f.flag("forecast.synthetic.enabled");
  syn.start = f.time("forecast.synthetic.start");
  syn.duration_s = f.duration_s("forecast.synthetic.duration");
  syn.step_s = f.duration_s("forecast.synthetic.step");
  syn.resolution_m = f.positive_at_most("forecast.synthetic.resolution_m", kMaxSyntheticResolutionM, "m");
  if (!(syn.step_s > 0)) f.fail("forecast.synthetic.step", "a positive duration");
  syn.layers = f.integer("forecast.synthetic.layers");
  if (syn.layers < 1 || syn.layers > 50) f.fail("forecast.synthetic.layers", "a number of sigma layers from 1 to 50");
  syn.exchange_speed_mps = f.non_negative("forecast.synthetic.exchange_speed_mps");
  if (syn.exchange_speed_mps > 2) f.fail("forecast.synthetic.exchange_speed_mps", "an exchange flow of at most 2 m/s");
  if (syn.enabled && s.forecast.path.empty()) s.forecast.path = (s.work_dir / kSyntheticForecastFile).string();
  syn.land_mask = f.file_path("forecast.synthetic.land_mask");
  if (syn.enabled && !fs::exists(syn.land_mask))
    f.fail("forecast.synthetic.land_mask", "an existing land mask raster (not found: " + syn.land_mask.string() + ")");
}

void read_area(const ScenarioFile& f, Scenario& s) {
  s.area.crs = f.text("area.crs");
  s.area.lon_min = f.number("area.lon_min");
  s.area.lon_max = f.number("area.lon_max");
  s.area.lat_min = f.number("area.lat_min");
  s.area.lat_max = f.number("area.lat_max");
  s.area.polygon = f.file_path("area.polygon");
  s.area.resolution_m = f.positive_at_most("area.resolution_m", kMaxResolutionM, "m");
  const bool box = s.area.lon_max > s.area.lon_min && s.area.lat_max > s.area.lat_min;
  const bool empty_box = s.area.lon_max == s.area.lon_min && s.area.lat_max == s.area.lat_min;
  if (!box && !empty_box) f.fail("area.lon_max", "lon_max > lon_min and lat_max > lat_min");
  if (!s.area.polygon.empty() && !fs::exists(s.area.polygon))
    f.fail("area.polygon", "an existing OGR file (not found: " + s.area.polygon.string() + ")");
}

void read_obstacles(const ScenarioFile& f, Scenario& s) {
  s.obstacles.model_land = f.flag("obstacles.model_land");
  s.obstacles.outside_model = f.flag("obstacles.outside_model");
  s.obstacles.land_polygons = f.file_path("obstacles.land_polygons");
  if (!s.obstacles.land_polygons.empty() && !fs::exists(s.obstacles.land_polygons))
    f.fail("obstacles.land_polygons", "an existing OGR file (not found: " + s.obstacles.land_polygons.string() + ")");
  for (std::size_t k = 0; k < f.list_size("obstacles.exclusion_zones"); ++k) {
    const std::string key = "obstacles.exclusion_zones[" + std::to_string(k) + "]";
    const fs::path p = f.file_path(key);
    if (!fs::exists(p)) f.fail(key, "an existing OGR file (not found: " + p.string() + ")");
    s.obstacles.exclusion_zones.push_back(p);
  }
}

void read_window(const ScenarioFile& f, Scenario& s) {
  auto& w = s.window;
  const std::string start = f.text("window.start");
  if (start == "first_forecast_time") {
    w.start_kind = WindowSpec::Start::first_forecast_time;
  } else if (start == "low_tide") {
    w.start_kind = WindowSpec::Start::low_tide;
    w.low_tide_after = f.time("window.low_tide_after");
    const Place station = read_place(f, "window.tide_station", true);
    if (!station.geo) f.fail("window.tide_station.lon", "lon/lat of the tide station");
    w.tide_station = station.geo;
  } else if (const auto t = parse_calendar_time(start)) {
    w.start_kind = WindowSpec::Start::explicit_time;
    w.start = *t;
  } else {
    f.fail("window.start", "an ISO 8601 UTC time of a day that exists, first_forecast_time or low_tide");
  }
  w.duration_s = f.duration_s("window.duration");
  w.departure_step_s = f.duration_s("window.departure_step");
  w.arrival_margin_s = f.duration_s("window.arrival_margin");
  if (!(w.departure_step_s > 0)) f.fail("window.departure_step", "a positive duration");
  if (w.departure_step_s > w.duration_s && w.duration_s > 0)
    f.fail("window.departure_step", "a step no longer than window.duration");
  if (w.duration_s / w.departure_step_s > kMaxDepartures)
    f.fail("window.departure_step", "a step giving at most " + std::to_string(kMaxDepartures) +
                                        " departures over window.duration");
}

void read_solver(const ScenarioFile& f, Scenario& s) {
  s.solver = SolverSettings::preset(f.choice("solver.preset", {"fast", "default", "accurate"}));
  s.solver.terminal = f.choice("solver.terminal", {"unreachable", "hold_last"}) == "hold_last"
                          ? TerminalCondition::hold_last
                          : TerminalCondition::unreachable;
  if (f.text("solver.internal_step") != "auto") {
    s.solver.internal_step_s = f.duration_s("solver.internal_step");
    if (!(s.solver.internal_step_s > 0)) f.fail("solver.internal_step", "a positive duration or auto");
  }
  if (const auto L = f.optional_number("solver.max_step_length_m")) {
    if (!(*L > 0)) f.fail("solver.max_step_length_m", "a positive length in metres");
    s.solver.max_step_length_m = *L;
    s.solver.max_step_cells = std::numeric_limits<double>::infinity();  // a length given is the length used
  }
  s.solver.approach_reach_m = f.number("solver.approach_reach_m");
  if (!(s.solver.approach_reach_m >= 0 && s.solver.approach_reach_m <= 1e5))
    f.fail("solver.approach_reach_m", "a distance in metres from 0 (no flown approaches) to 100000");
  s.solver.target_refinement = f.integer("solver.target_refinement");
  if (s.solver.target_refinement < 1 || s.solver.target_refinement > 4)
    f.fail("solver.target_refinement", "a factor from 1 (no finer grid next to the target) to 4");
  if (f.text("solver.unreachable_value") != "auto")
    s.solver.unreachable_s = f.duration_s("solver.unreachable_value");
  if (f.text("solver.max_memory_gib") == "auto") s.max_memory_bytes = 0.8 * physical_memory_bytes();
  else s.max_memory_bytes = f.positive("solver.max_memory_gib") * 1073741824.0;
  s.solver.threads = f.integer("solver.threads");
  if (s.solver.threads < 0 || s.solver.threads > kMaxThreads)
    f.fail("solver.threads", "0 (all cores) or a count from 1 to " + std::to_string(kMaxThreads));
}

void read_deployment(const ScenarioFile& f, Scenario& s) {
  for (std::size_t k = 0; k < f.list_size("deployment.allowed_departures"); ++k) {
    const std::string key = "deployment.allowed_departures[" + std::to_string(k) + "]";
    check_keys(f, key, {"from", "to"});
    const UtcSeconds from = f.time(key + ".from"), to = f.time(key + ".to");
    if (!(to >= from)) f.fail(key + ".to", "a time not before 'from'");
    s.deployment.allowed_departures.push_back({from, to});
  }
  for (std::size_t k = 0; k < f.list_size("deployment.isochrone_departures"); ++k)
    s.deployment.isochrone_departures.push_back(
        f.time("deployment.isochrone_departures[" + std::to_string(k) + "]"));
  s.deployment.isochrone_step_s = f.duration_s("deployment.isochrone_step");
  if (!(s.deployment.isochrone_step_s > 0)) f.fail("deployment.isochrone_step", "a positive duration");
  s.deployment.candidate_area = f.file_path("deployment.candidate_area");
}

void read_rendezvous(const ScenarioFile& f, Scenario& s) {
  for (std::size_t k = 0; k < f.list_size("rendezvous"); ++k) {
    const std::string key = "rendezvous[" + std::to_string(k) + "]";
    check_keys(f, key, {"name", "leader", "band", "followers"});
    check_keys(f, key + ".leader", {"lon", "lat", "x_m", "y_m", "departure", "speed_mps"});
    RendezvousPlan plan;
    plan.name = f.text(key + ".name");
    if (!plan.name.empty() && !plain_name(plan.name)) f.fail(key + ".name", kPlainName);  // in file names
    if (plan.name.empty()) plan.name = "rendezvous-" + std::to_string(k + 1);
    plan.leader_start = read_place(f, key + ".leader", true);
    plan.leader_departure = f.time(key + ".leader.departure");
    plan.leader_speed_mps = f.is_null(key + ".leader.speed_mps") ? s.vehicle.speed_mps
                                                                  : f.positive_at_most(key + ".leader.speed_mps", kMaxSpeedMps, "m/s");
    plan.band_s = f.is_null(key + ".band") ? 900.0 : f.duration_s(key + ".band");
    for (std::size_t m = 0; m < f.list_size(key + ".followers"); ++m) {
      const std::string fk = key + ".followers[" + std::to_string(m) + "]";
      check_keys(f, fk, {"name", "speed_mps", "departure", "start"});
      RendezvousFollower fo;
      fo.name = f.text(fk + ".name");
      if (!fo.name.empty() && !plain_name(fo.name)) f.fail(fk + ".name", kPlainName);
      if (fo.name.empty()) fo.name = "vehicle-" + std::to_string(m + 2);
      fo.speed_mps = f.is_null(fk + ".speed_mps") ? s.vehicle.speed_mps : f.positive_at_most(fk + ".speed_mps", kMaxSpeedMps, "m/s");
      const std::string dep = f.is_null(fk + ".departure") ? "same" : f.choice(fk + ".departure", {"same", "free"});
      fo.free_departure = dep == "free";
      if (!f.is_null(fk + ".start")) {
        check_keys(f, fk + ".start", {"lon", "lat", "x_m", "y_m"});
        fo.start = read_place(f, fk + ".start", true);
      }
      plan.followers.push_back(fo);
    }
    s.rendezvous.push_back(plan);
  }
}

}  // namespace

std::optional<double> parse_depth_m(const std::string& text) {
  if (text.size() < 2 || text.back() != 'm') return std::nullopt;
  try {
    std::size_t used = 0;
    const double d = std::stod(text.substr(0, text.size() - 1), &used);
    if (used != text.size() - 1 || !(d >= 0)) return std::nullopt;
    return d;
  } catch (const std::logic_error&) {
    return std::nullopt;
  }
}

void Scenario::check_memory(double need_bytes, const std::string& what, const std::string& remedy) const {
  if (need_bytes > max_memory_bytes)
    throw InputError(what + " needs " + size_text(need_bytes) + ", more than the " + size_text(max_memory_bytes) +
                     " allowed (solver.max_memory_gib); " + remedy);
}

std::vector<double> Scenario::speeds() const {
  std::vector<double> out{vehicle.speed_mps};
  auto add = [&](double v) {
    for (double s : out)
      if (same_speed(s, v)) return;
    out.push_back(v);
  };
  for (const auto& plan : rendezvous) {
    add(plan.leader_speed_mps);
    for (const auto& fo : plan.followers) add(fo.speed_mps);
  }
  return out;
}

namespace {

Scenario read_scenario(const fs::path& scenario_file, const fs::path& defaults_file) {
  const ScenarioFile f = ScenarioFile::load(scenario_file, defaults_file);
  Scenario s;
  s.file = scenario_file;
  s.name = f.text("name");
  if (s.name.empty()) {
    s.name = scenario_file.stem().string();
    if (!plain_name(s.name))
      throw InputError(scenario_file.string() + ": key 'name': expected " + kPlainName + "; unset, it is the file's name, " +
                       shown_value(s.name) + " (set name: or rename the file)");
  } else if (!plain_name(s.name)) {
    f.fail("name", kPlainName);
  }
  const std::string work = f.path_text("work_dir");
  s.work_dir = work.empty() ? fs::path("out") / s.name : fs::path(work);
  read_forecast(f, s);
  read_area(f, s);
  read_obstacles(f, s);
  // Vehicle and rendezvous names become parts of file names (value_NAME.tif), maps.nc
  // variables and GeoPackage fields, and appear in log records: plain names, like `name`.
  s.vehicle.name = f.text("vehicle.name");
  if (!plain_name(s.vehicle.name)) f.fail("vehicle.name", kPlainName);
  s.vehicle.speed_mps = f.positive_at_most("vehicle.speed_mps", kMaxSpeedMps, "m/s");
  s.vehicle.min_depth_m = f.non_negative("vehicle.min_depth_m");
  if (s.vehicle.min_depth_m > kMaxDepthM) f.fail("vehicle.min_depth_m", "a depth of at most 11000 m");
  read_energy(f, s);
  read_depth(f, s);
  s.target.centre = read_place(f, "target", true);
  s.target.radius_m = f.positive_at_most("target.radius_m", kMaxRadiusM, "m");
  read_window(f, s);
  read_solver(f, s);
  read_deployment(f, s);
  read_rendezvous(f, s);
  read_mission(f, s);
  read_ensemble(f, s);
  s.exports.figures = f.flag("export.figures");
  s.exports.report = f.flag("export.report");
  s.exports.value_contours_after_s = f.duration_s("export.value_contours_after");
  s.exports.value_contours_step_s = f.duration_s("export.value_contours_step");
  if (!(s.exports.value_contours_step_s > 0)) f.fail("export.value_contours_step", "a positive duration");
  s.stage_timeout_s = f.duration_s("run.stage_timeout");
  s.stage_timeout_text = f.text("run.stage_timeout");
  if (!(s.stage_timeout_s > 0)) f.fail("run.stage_timeout", "a positive duration such as 2h");
  return s;
}

}  // namespace

Scenario load_scenario(const fs::path& scenario_file, const fs::path& defaults_file) {
  try {
    return read_scenario(scenario_file, defaults_file);
  } catch (const YAML::Exception& e) {  // a node of a kind no reader expected
    throw InputError(scenario_file.string() + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

}  // namespace tideplan
