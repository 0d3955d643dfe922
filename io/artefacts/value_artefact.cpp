#include "io/artefacts/value_artefact.hpp"

#include <cmath>

#include "core/errors.hpp"
#include "io/atomic_output.hpp"
#include "io/cf_time.hpp"

namespace fs = std::filesystem;

namespace tideplan {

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
  return a;
}

}  // namespace tideplan
