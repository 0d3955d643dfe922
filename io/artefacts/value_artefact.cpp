#include "io/artefacts/value_artefact.hpp"

#include <cmath>

#include "core/errors.hpp"
#include "io/atomic_output.hpp"
#include "io/cf_time.hpp"

namespace fs = std::filesystem;

namespace tideplan {
namespace {

// A stack of value functions on a shared grid, the first possibly on fewer departures than the
// others (the launch window, the start of the later stages' departures): stored on the later
// departures, the first padded with M, its own count in the attribute `launch_departures`.
void define_stack(NcFile& nc, const std::string& var, const std::string& dim, const std::vector<ValueFunction>& stack,
                  const std::string& long_name) {
  nc.define_dim(dim, stack.size());
  nc.define_var(var, NC_FLOAT, {dim, "mission_time", "y", "x"}, true);
  nc.put_att(var, "long_name", long_name);
  nc.put_att(var, "units", "s");
  nc.put_att_typed(var, "_FillValue", NC_FLOAT, {stack.front().unreachable_s});
  nc.put_att(var, "launch_departures", double(stack.front().departures.size()));
  attach_grid_mapping(nc, var);
}

void write_stack(NcFile& nc, const std::string& var, const std::vector<ValueFunction>& stack, std::size_t times) {
  const ValueFunction& any = stack.front();
  const std::size_t layer = any.grid.size();
  for (std::size_t k = 0; k < stack.size(); ++k) {
    std::vector<float> padded = stack[k].seconds;
    padded.resize(layer * times, static_cast<float>(any.unreachable_s));
    nc.write_slab(var, {k, 0, 0, 0}, {1, times, std::size_t(any.grid.ny), std::size_t(any.grid.nx)}, padded.data());
  }
}

std::vector<ValueFunction> read_stack(const NcFile& nc, const std::string& var, const std::string& dim,
                                      const ValueFunction& like, const std::vector<UtcSeconds>& times) {
  std::vector<ValueFunction> out;
  if (!nc.has_var(var)) return out;
  const std::size_t first = static_cast<std::size_t>(nc.number_att(var, "launch_departures").value_or(0));
  if (first < 1 || first > times.size()) nc.fail("variable '" + var + "': attribute 'launch_departures' out of range");
  const PlaneGrid& g = like.grid;
  for (std::size_t k = 0; k < nc.dim_length(dim); ++k) {
    ValueFunction v = like;
    const std::size_t n = k == 0 ? first : times.size();
    v.departures.assign(times.begin(), times.begin() + n);
    v.seconds = nc.read_floats(var, {k, 0, 0, 0}, {1, n, std::size_t(g.ny), std::size_t(g.nx)});
    out.push_back(std::move(v));
  }
  return out;
}

}  // namespace

void write_values(const fs::path& path, const ValueArtefact& a, const Provenance& prov) {
  if (a.by_speed.empty()) throw std::logic_error("write_values: no value function");
  const ValueFunction& first = a.by_speed.front();
  AtomicOutput out(path);
  {
    NcFile nc = NcFile::create(out.temporary());
    Provenance p = prov;
    if (p.title.empty()) p.title = "tideplan value function: least time to the target";
    write_global_attributes(nc, p);
    put_target_attributes(nc, a.target);
    nc.put_att("", "unreachable_value_s", first.unreachable_s);
    nc.put_att("", "horizon_end", format_iso8601(first.horizon_end));
    nc.put_att("", "solver_method", "semi-Lagrangian dynamic programming, one backward march (docs/solver.md)");
    nc.put_att("", "solver_terminal",
               a.settings.terminal == TerminalCondition::hold_last ? "hold_last" : "unreachable");
    nc.put_att("", "solver_max_step_length_m", a.settings.max_step_length_m);
    nc.put_att("", "solver_internal_step_s", a.settings.internal_step_s);
    nc.put_att("", "solver_approach_reach_m", a.settings.approach_reach_m);
    define_time_axis(nc, "time", first.departures.size(), "departure time");
    nc.define_dim("speed", a.by_speed.size());
    nc.define_var("speed", NC_DOUBLE, {"speed"});
    nc.put_att("speed", "long_name", "vehicle speed through the water");
    nc.put_att("speed", "units", "m s-1");
    define_plane_axes(nc, first.grid, a.crs_wkt);
    nc.define_var("value_function", NC_FLOAT, {"speed", "time", "y", "x"}, true);
    nc.put_att("value_function", "long_name", "least time to reach the target when leaving at this time");
    nc.put_att("value_function", "units", "s");
    nc.put_att("value_function", "unreachable_value", first.unreachable_s);
    // Every unreachable cell holds exactly M (the solver publishes V < M / 2 or M): as the
    // fill value, GDAL, QGIS and xarray read it as missing instead of as a 180 h journey.
    nc.put_att_typed("value_function", "_FillValue", NC_FLOAT, {first.unreachable_s});
    nc.put_att_typed("value_function", "valid_max", NC_FLOAT, {0.5 * first.unreachable_s});
    nc.put_att("value_function", "comment",
               "unreachable cells (the target cannot be reached by horizon_end, obstacles, cells cut off) "
               "hold unreachable_value, which is also the _FillValue");
    attach_grid_mapping(nc, "value_function");
    const std::vector<UtcSeconds>& later =
        a.mission_stages.empty() ? first.departures : a.mission_stages.back().departures;
    if (!a.mission_stages.empty()) {
      define_time_axis(nc, "mission_time", later.size(), "departure time of a mission stage");
      define_stack(nc, "mission_value", "stage", a.mission_stages,
                   "least time to the end of the mission from leaving at this time for this stage's site");
      if (!a.greedy_legs.empty())
        define_stack(nc, "greedy_value", "greedy_leg", a.greedy_legs, "least time to this leg's site, nothing after");
    }
    nc.end_definitions();
    nc.write("time", first.departures.data());
    std::vector<double> speeds;
    for (const auto& v : a.by_speed) speeds.push_back(v.speed_mps);
    nc.write("speed", speeds.data());
    write_plane_axes(nc, first.grid);
    const std::size_t nt = first.departures.size();
    for (std::size_t s = 0; s < a.by_speed.size(); ++s)
      nc.write_slab("value_function", {s, 0, 0, 0},
                    {1, nt, std::size_t(first.grid.ny), std::size_t(first.grid.nx)},
                    a.by_speed[s].seconds.data());
    if (!a.mission_stages.empty()) {
      nc.write("mission_time", later.data());
      write_stack(nc, "mission_value", a.mission_stages, later.size());
      if (!a.greedy_legs.empty()) write_stack(nc, "greedy_value", a.greedy_legs, later.size());
    }
    nc.close();
  }
  out.commit();
}

ValueArtefact read_values(const fs::path& path) {
  const NcFile nc = NcFile::open(path);
  ValueArtefact a;
  const auto dims = nc.var_dims("value_function");
  if (dims != std::vector<std::string>{"speed", "time", "y", "x"})
    nc.fail("variable 'value_function' must have dimensions (speed, time, y, x)");
  bool flipped;
  PlaneGrid g = read_plane_axes(nc, flipped, a.crs_wkt, "value_function");
  if (flipped) nc.fail("coordinate 'y' must increase in value.nc");
  const std::vector<UtcSeconds> times = read_cf_times(nc, "time");
  const std::vector<double> speeds = nc.read_doubles("speed");
  a.target = read_target_attributes(nc);
  const double M = required_global_number(nc, "unreachable_value_s");
  const UtcSeconds horizon = parse_iso8601(nc.text_att("", "horizon_end").value_or("")).value_or(times.back());
  for (std::size_t s = 0; s < speeds.size(); ++s) {
    ValueFunction v;
    v.grid = g;
    v.departures = times;
    v.speed_mps = speeds[s];
    v.unreachable_s = M;
    v.horizon_end = horizon;
    v.seconds = nc.read_floats("value_function", {s, 0, 0, 0},
                               {1, times.size(), std::size_t(g.ny), std::size_t(g.nx)});
    a.by_speed.push_back(std::move(v));
  }
  if (nc.has_var("mission_value")) {
    const std::vector<UtcSeconds> later = read_cf_times(nc, "mission_time");
    ValueFunction like;
    like.grid = g;
    like.speed_mps = speeds.front();
    like.unreachable_s = M;
    like.horizon_end = horizon;
    a.mission_stages = read_stack(nc, "mission_value", "stage", like, later);
    a.greedy_legs = read_stack(nc, "greedy_value", "greedy_leg", like, later);
  }
  return a;
}

}  // namespace tideplan
