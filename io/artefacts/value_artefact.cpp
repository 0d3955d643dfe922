#include "io/artefacts/value_artefact.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "core/errors.hpp"
#include "core/solver/shore_points.hpp"
#include "io/atomic_output.hpp"
#include "io/cf_time.hpp"

namespace fs = std::filesystem;

namespace tideplan {
namespace {

// The settings of the solve, every one that shapes V (not the thread count), as global
// attributes `solver_<name>`, and read back whole: derive's paths fly the final approach V
// assumes (planners/trajectory.cpp), and a later reader of any other gets the solve's value, not
// a default. An attribute a file lacks (an older value.nc) comes back as the default.
void put_solver_settings(NcFile& nc, const SolverSettings& s) {
  nc.put_att("", "solver_terminal", s.terminal == TerminalCondition::hold_last ? "hold_last" : "unreachable");
  nc.put_att("", "solver_internal_step_s", s.internal_step_s);
  nc.put_att("", "solver_max_step_length_m", s.max_step_length_m);
  nc.put_att("", "solver_max_step_cells", s.max_step_cells);
  nc.put_att("", "solver_approach_reach_m", s.approach_reach_m);
  nc.put_att("", "solver_approach_every_s", s.approach_every_s);
  nc.put_att("", "solver_approach_step_cells", s.approach_step_cells);
  nc.put_att("", "solver_target_refinement", static_cast<double>(s.target_refinement));
  nc.put_att("", "solver_unreachable_s", s.unreachable_s);
  nc.put_att("", "solver_steady_tolerance_s", s.steady_tolerance_s);
  nc.put_att("", "solver_steady_max_sweeps", static_cast<double>(s.steady_max_sweeps));
}

SolverSettings read_solver_settings(const NcFile& nc) {
  SolverSettings s;
  if (const auto terminal = nc.text_att("", "solver_terminal")) {
    if (*terminal == "hold_last") s.terminal = TerminalCondition::hold_last;
    else if (*terminal != "unreachable")
      nc.fail("attribute 'solver_terminal' must be 'unreachable' or 'hold_last', not '" + *terminal + "'");
  }
  auto number = [&](const char* name, double fallback) { return nc.number_att("", name).value_or(fallback); };
  auto count = [&](const char* name, int fallback) {
    const double v = number(name, fallback);
    if (!(v >= 1 && v <= 1e6 && v == std::floor(v)))
      nc.fail(std::string("attribute '") + name + "' must be a whole number >= 1");
    return static_cast<int>(v);
  };
  s.internal_step_s = number("solver_internal_step_s", s.internal_step_s);
  s.max_step_length_m = number("solver_max_step_length_m", s.max_step_length_m);
  s.max_step_cells = number("solver_max_step_cells", s.max_step_cells);
  s.approach_reach_m = number("solver_approach_reach_m", s.approach_reach_m);
  s.approach_every_s = number("solver_approach_every_s", s.approach_every_s);
  s.approach_step_cells = number("solver_approach_step_cells", s.approach_step_cells);
  s.target_refinement = count("solver_target_refinement", s.target_refinement);
  s.unreachable_s = number("solver_unreachable_s", s.unreachable_s);
  s.steady_tolerance_s = number("solver_steady_tolerance_s", s.steady_tolerance_s);
  s.steady_max_sweeps = count("solver_steady_max_sweeps", s.steady_max_sweeps);
  return s;
}

// The shore points' values along a time axis, as value_function.
void define_shore_values(NcFile& nc, const std::string& var, const std::string& time_dim, double unreachable_s) {
  nc.define_var(var, NC_FLOAT, {"speed", time_dim, "shore_edge"}, true);
  nc.put_att(var, "long_name", "least time to reach the target from the shore point of edge shore_edge at this time");
  nc.put_att(var, "units", "s");
  nc.put_att_typed(var, "_FillValue", NC_FLOAT, {unreachable_s});
  nc.put_att(var, "comment", "unreachable_value (the _FillValue) where the edge does not cross the shoreline at this time "
                             "or the target cannot be reached from its crossing");
}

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

// The least-energy value function: its layers on the departures and en-route times of the
// speeds' (checked), its candidate speeds and cost rates as attributes.
void define_energy(NcFile& nc, const ValueFunction& e, bool en_route) {
  for (const char* var : {"energy_value", "energy_en_route"}) {
    if (var == std::string("energy_en_route") && !en_route) continue;
    nc.define_var(var, NC_FLOAT, {var == std::string("energy_value") ? "time" : "en_route_time", "y", "x"}, true);
    nc.put_att(var, "long_name", var == std::string("energy_value")
                                     ? "least energy to reach the target when leaving at this time, the vehicle choosing its speed"
                                     : "least energy to reach the target from here at this time, after the last departure");
    nc.put_att(var, "units", e.cost.unit);
    nc.put_att(var, "unreachable_value", e.unreachable_s);
    nc.put_att_typed(var, "_FillValue", NC_FLOAT, {e.unreachable_s});
    nc.put_att_typed(var, "valid_max", NC_FLOAT, {0.5 * e.unreachable_s});
    nc.put_att(var, "candidate_speeds_mps", e.cost.speeds_mps);
    nc.put_att(var, "cost_rates", e.cost.rates);
    nc.put_att(var, "cost_rates_units", e.cost.unit + " s-1");
    nc.put_att(var, "time_weight_j_per_s", e.cost.time_weight);
    attach_grid_mapping(nc, var);
  }
}

// The least costs at more time weights: a stack on the energy value function's times, the
// weights as coordinate, each weight's cost rates in one attribute (weight-major). Unreachable
// cells all hold the largest weight's M, the variables' one _FillValue.
double pareto_fill(const std::vector<ValueFunction>& pareto) {
  double M = 0;
  for (const ValueFunction& v : pareto) M = std::max(M, v.unreachable_s);
  return M;
}

void define_pareto(NcFile& nc, const std::vector<ValueFunction>& pareto, bool en_route) {
  nc.define_dim("pareto_weight", pareto.size());
  nc.define_var("pareto_weight", NC_DOUBLE, {"pareto_weight"});
  nc.put_att("pareto_weight", "long_name", "time weight: what a second under way costs besides the energy");
  nc.put_att("pareto_weight", "units", "J s-1");
  std::vector<double> rates;
  for (const ValueFunction& v : pareto) rates.insert(rates.end(), v.cost.rates.begin(), v.cost.rates.end());
  for (const char* var : {"pareto_energy_value", "pareto_energy_en_route"}) {
    const bool departures = var == std::string("pareto_energy_value");
    if (!departures && !en_route) continue;
    nc.define_var(var, NC_FLOAT, {"pareto_weight", departures ? "time" : "en_route_time", "y", "x"}, true);
    nc.put_att(var, "long_name",
               "least energy plus the time weight times the time to reach the target, the vehicle choosing its speed");
    nc.put_att(var, "units", pareto.front().cost.unit);
    nc.put_att(var, "unreachable_value", pareto_fill(pareto));
    nc.put_att_typed(var, "_FillValue", NC_FLOAT, {pareto_fill(pareto)});
    nc.put_att(var, "candidate_speeds_mps", pareto.front().cost.speeds_mps);
    nc.put_att(var, "cost_rates", rates);
    attach_grid_mapping(nc, var);
  }
}

void write_pareto(NcFile& nc, const std::vector<ValueFunction>& pareto, std::size_t departures, std::size_t en_route) {
  const float M = static_cast<float>(pareto_fill(pareto));
  const PlaneGrid& g = pareto.front().grid;
  for (std::size_t w = 0; w < pareto.size(); ++w) {
    auto filled = [&](std::vector<float> v) {
      for (float& x : v)
        if (!pareto[w].reachable(x)) x = M;
      return v;
    };
    nc.write_slab("pareto_energy_value", {w, 0, 0, 0}, {1, departures, std::size_t(g.ny), std::size_t(g.nx)},
                  filled(pareto[w].seconds).data());
    if (en_route > 0)
      nc.write_slab("pareto_energy_en_route", {w, 0, 0, 0}, {1, en_route, std::size_t(g.ny), std::size_t(g.nx)},
                    filled(pareto[w].en_route_seconds).data());
  }
}

std::vector<ValueFunction> read_pareto(const NcFile& nc, const ValueFunction& energy) {
  std::vector<ValueFunction> out;
  if (!nc.has_var("pareto_energy_value")) return out;
  const std::vector<double> weights = nc.read_doubles("pareto_weight");
  const std::vector<double> speeds = nc.numbers_att("pareto_energy_value", "candidate_speeds_mps");
  const std::vector<double> rates = nc.numbers_att("pareto_energy_value", "cost_rates");
  const auto M = nc.number_att("pareto_energy_value", "unreachable_value");
  if (nc.var_dims("pareto_energy_value") != std::vector<std::string>{"pareto_weight", "time", "y", "x"} || !M ||
      rates.size() != weights.size() * speeds.size())
    nc.fail("variable 'pareto_energy_value' must have dimensions (pareto_weight, time, y, x), attributes "
            "unreachable_value and a cost rate per weight and candidate speed");
  const PlaneGrid& g = energy.grid;
  for (std::size_t w = 0; w < weights.size(); ++w) {
    ValueFunction v = energy;
    v.cost.speeds_mps = speeds;
    v.cost.rates.assign(rates.begin() + w * speeds.size(), rates.begin() + (w + 1) * speeds.size());
    v.cost.time_weight = weights[w];
    v.unreachable_s = *M;
    v.seconds = nc.read_floats("pareto_energy_value", {w, 0, 0, 0}, {1, v.departures.size(), std::size_t(g.ny), std::size_t(g.nx)});
    if (!v.en_route_times.empty())
      v.en_route_seconds = nc.read_floats("pareto_energy_en_route", {w, 0, 0, 0},
                                          {1, v.en_route_times.size(), std::size_t(g.ny), std::size_t(g.nx)});
    out.push_back(std::move(v));
  }
  return out;
}

ValueFunction read_energy(const NcFile& nc, const ValueFunction& like) {
  ValueFunction e = like;
  e.cost.speeds_mps = nc.numbers_att("energy_value", "candidate_speeds_mps");
  e.cost.rates = nc.numbers_att("energy_value", "cost_rates");
  e.cost.unit = nc.text_att("energy_value", "units").value_or("");
  e.cost.time_weight = nc.number_att("energy_value", "time_weight_j_per_s").value_or(0);
  const auto M = nc.number_att("energy_value", "unreachable_value");
  if (nc.var_dims("energy_value") != std::vector<std::string>{"time", "y", "x"} || !M || e.cost.unit.empty())
    nc.fail("variable 'energy_value' must have dimensions (time, y, x) and attributes units and unreachable_value");
  try {
    e.cost.check("variable 'energy_value'");
  } catch (const InputError& err) {
    nc.fail(std::string(err.what()) + " (attributes candidate_speeds_mps, cost_rates)");
  }
  e.unreachable_s = *M;
  e.speed_mps = e.cost.top_speed();
  const PlaneGrid& g = like.grid;
  e.seconds = nc.read_floats("energy_value", {0, 0, 0}, {like.departures.size(), std::size_t(g.ny), std::size_t(g.nx)});
  if (!like.en_route_times.empty()) {
    if (nc.var_dims("energy_en_route") != std::vector<std::string>{"en_route_time", "y", "x"})
      nc.fail("variable 'energy_en_route' must have dimensions (en_route_time, y, x)");
    e.en_route_seconds =
        nc.read_floats("energy_en_route", {0, 0, 0}, {like.en_route_times.size(), std::size_t(g.ny), std::size_t(g.nx)});
  }
  e.shore_edges.clear();  // none kept: a sampler fits the cut cells (core/solver/shore_fit.hpp)
  e.shore_seconds.clear();
  return e;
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
    put_solver_settings(nc, a.settings);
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
    const std::size_t en_route = first.en_route_times.size();
    if (en_route > 0) {
      define_time_axis(nc, "en_route_time", en_route, "time en route, between the departures and after the last");
      nc.define_var("value_en_route", NC_FLOAT, {"speed", "en_route_time", "y", "x"}, true);
      nc.put_att("value_en_route", "long_name",
                 "least time to reach the target from here at this time, between the departures or after the last: for paths under way");
      nc.put_att("value_en_route", "units", "s");
      nc.put_att("value_en_route", "unreachable_value", first.unreachable_s);
      nc.put_att_typed("value_en_route", "_FillValue", NC_FLOAT, {first.unreachable_s});
      nc.put_att_typed("value_en_route", "valid_max", NC_FLOAT, {0.5 * first.unreachable_s});
      attach_grid_mapping(nc, "value_en_route");
    }
    const std::size_t shore = first.shore_edges.size();
    if (shore > 0) {
      nc.define_dim("shore_edge", shore);
      nc.define_var("shore_edge", NC_INT, {"shore_edge"});
      nc.put_att("shore_edge", "long_name", "grid edge whose crossing by the shoreline is a shore point");
      nc.put_att("shore_edge", "comment",
                 "edges numbered horizontal first, (i, j)-(i+1, j) as j (nx - 1) + i, then vertical, (i, j)-(i, j+1) as "
                 "(nx - 1) ny + j nx + i; the crossing is where the water clearance of flow.nc, linear along the edge, is 0");
      define_shore_values(nc, "value_shore", "time", first.unreachable_s);
      if (en_route > 0) define_shore_values(nc, "value_en_route_shore", "en_route_time", first.unreachable_s);
    }
    const std::vector<UtcSeconds>& later =
        a.mission_stages.empty() ? first.departures : a.mission_stages.back().departures;
    if (!a.mission_stages.empty()) {
      define_time_axis(nc, "mission_time", later.size(), "departure time of a mission stage");
      define_stack(nc, "mission_value", "stage", a.mission_stages,
                   "least time to the end of the mission from leaving at this time for this stage's site");
      if (!a.greedy_legs.empty())
        define_stack(nc, "greedy_value", "greedy_leg", a.greedy_legs, "least time to this leg's site, nothing after");
    }
    if (a.energy) {
      if (a.energy->departures != first.departures || a.energy->en_route_times != first.en_route_times)
        throw std::logic_error("value.nc: the energy value function's times differ from the speeds'");
      define_energy(nc, *a.energy, en_route > 0);
      if (!a.pareto.empty()) define_pareto(nc, a.pareto, en_route > 0);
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
    if (en_route > 0) {
      nc.write("en_route_time", first.en_route_times.data());
      for (std::size_t s = 0; s < a.by_speed.size(); ++s) {
        if (a.by_speed[s].en_route_times != first.en_route_times)
          throw std::logic_error("value.nc: the speeds' value functions differ in their en-route times");
        nc.write_slab("value_en_route", {s, 0, 0, 0},
                      {1, en_route, std::size_t(first.grid.ny), std::size_t(first.grid.nx)},
                      a.by_speed[s].en_route_seconds.data());
      }
    }
    if (shore > 0) {
      std::vector<int> edges(first.shore_edges.begin(), first.shore_edges.end());
      nc.write("shore_edge", edges.data());
      for (std::size_t s = 0; s < a.by_speed.size(); ++s) {
        if (a.by_speed[s].shore_edges != first.shore_edges)
          throw std::logic_error("value.nc: the speeds' value functions differ in their shore points");
        const float* values = a.by_speed[s].shore_seconds.data();
        nc.write_slab("value_shore", {s, 0, 0}, {1, nt, shore}, values);
        if (en_route > 0) nc.write_slab("value_en_route_shore", {s, 0, 0}, {1, en_route, shore}, values + nt * shore);
      }
    }
    if (!a.mission_stages.empty()) {
      nc.write("mission_time", later.data());
      write_stack(nc, "mission_value", a.mission_stages, later.size());
      if (!a.greedy_legs.empty()) write_stack(nc, "greedy_value", a.greedy_legs, later.size());
    }
    if (a.energy) {
      nc.write_slab("energy_value", {0, 0, 0}, {nt, std::size_t(first.grid.ny), std::size_t(first.grid.nx)},
                    a.energy->seconds.data());
      if (en_route > 0)
        nc.write_slab("energy_en_route", {0, 0, 0}, {en_route, std::size_t(first.grid.ny), std::size_t(first.grid.nx)},
                      a.energy->en_route_seconds.data());
      if (!a.pareto.empty()) {
        std::vector<double> weights;
        for (const ValueFunction& v : a.pareto) weights.push_back(v.cost.time_weight);
        nc.write("pareto_weight", weights.data());
        write_pareto(nc, a.pareto, nt, en_route);
      }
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
  a.settings = read_solver_settings(nc);
  const UtcSeconds horizon = parse_iso8601(nc.text_att("", "horizon_end").value_or("")).value_or(times.back());
  std::vector<UtcSeconds> en_route;
  if (nc.has_var("value_en_route")) {
    if (nc.var_dims("value_en_route") != std::vector<std::string>{"speed", "en_route_time", "y", "x"})
      nc.fail("variable 'value_en_route' must have dimensions (speed, en_route_time, y, x)");
    en_route = read_cf_times(nc, "en_route_time");
    for (std::size_t k = 0; k < en_route.size(); ++k)
      if (!(k == 0 || en_route[k] > en_route[k - 1]) || !(en_route[k] > times.front()) ||
          std::any_of(times.begin(), times.end(), [&](UtcSeconds d) { return std::fabs(d - en_route[k]) < 1e-3; }))
        nc.fail("coordinate 'en_route_time' must increase, start after the first departure time and hold none of the "
                "departure times");
  }
  std::vector<std::uint32_t> shore_edges;
  if (nc.has_var("value_shore")) {
    if (nc.var_dims("value_shore") != std::vector<std::string>{"speed", "time", "shore_edge"} ||
        (!en_route.empty() && nc.var_dims("value_en_route_shore") != std::vector<std::string>{"speed", "en_route_time", "shore_edge"}))
      nc.fail("variables 'value_shore' and 'value_en_route_shore' must have dimensions (speed, time or en_route_time, shore_edge)");
    const std::size_t edges = edge_count(g);
    for (const double e : nc.read_doubles("shore_edge")) {
      if (!(e >= 0 && e < double(edges)) || (!shore_edges.empty() && !(e > shore_edges.back())))
        nc.fail("variable 'shore_edge' must hold ascending edge numbers of the grid");
      shore_edges.push_back(static_cast<std::uint32_t>(e));
    }
  }
  for (std::size_t s = 0; s < speeds.size(); ++s) {
    ValueFunction v;
    v.grid = g;
    v.departures = times;
    v.speed_mps = speeds[s];
    v.unreachable_s = M;
    v.horizon_end = horizon;
    v.seconds = nc.read_floats("value_function", {s, 0, 0, 0},
                               {1, times.size(), std::size_t(g.ny), std::size_t(g.nx)});
    if (!en_route.empty()) {
      v.en_route_times = en_route;
      v.en_route_seconds = nc.read_floats("value_en_route", {s, 0, 0, 0},
                                          {1, en_route.size(), std::size_t(g.ny), std::size_t(g.nx)});
    }
    if (!shore_edges.empty()) {
      v.shore_edges = shore_edges;
      v.shore_seconds = nc.read_floats("value_shore", {s, 0, 0}, {1, times.size(), shore_edges.size()});
      if (!en_route.empty()) {
        const std::vector<float> later = nc.read_floats("value_en_route_shore", {s, 0, 0}, {1, en_route.size(), shore_edges.size()});
        v.shore_seconds.insert(v.shore_seconds.end(), later.begin(), later.end());
      }
    }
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
  if (nc.has_var("energy_value")) {
    a.energy = read_energy(nc, a.by_speed.front());
    a.pareto = read_pareto(nc, *a.energy);
  }
  return a;
}

}  // namespace tideplan
