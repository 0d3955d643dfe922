#include "io/artefacts/flow_artefact.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"
#include "io/atomic_output.hpp"
#include "io/cf_time.hpp"

namespace fs = std::filesystem;

namespace tideplan {
namespace {

void check_dims(const NcFile& nc, const std::string& var, bool time_optional) {
  const auto dims = nc.var_dims(var);
  const bool with_time = dims.size() == 3 && dims[0] == "time" && dims[1] == "y" && dims[2] == "x";
  const bool without = time_optional && dims.size() == 2 && dims[0] == "y" && dims[1] == "x";
  if (!with_time && !without)
    nc.fail("variable '" + var + "' must have dimensions (time, y, x)" + (time_optional ? " or (y, x)" : ""));
}

// Rows north to south in the file become tideplan's south-to-north order.
template <class T>
void flip_rows(std::vector<T>& data, const PlaneGrid& g) {
  const std::size_t layers = data.size() / g.size();
  for (std::size_t k = 0; k < layers; ++k)
    for (int j = 0; j < g.ny / 2; ++j)
      std::swap_ranges(data.begin() + k * g.size() + g.index(0, j),
                       data.begin() + k * g.size() + g.index(0, j) + g.nx,
                       data.begin() + k * g.size() + g.index(0, g.ny - 1 - j));
}

}  // namespace

FlowHeader read_flow_header(const fs::path& path) {
  const NcFile nc = NcFile::open(path);
  FlowHeader h;
  for (const char* v : {"u", "v"}) nc.var(v);
  check_dims(nc, "u", false);
  bool flipped;
  std::string wkt;
  h.grid = read_plane_axes(nc, flipped, wkt, "u");
  h.times = nc.dim_length("time");
  return h;
}

FlowField read_flow(const fs::path& path) {
  const NcFile nc = NcFile::open(path);
  FlowField f;
  for (const char* v : {"u", "v"}) {
    nc.var(v);
    check_dims(nc, v, false);
  }
  bool flipped = false;
  f.grid = read_plane_axes(nc, flipped, f.crs_wkt, "u");
  f.times = read_cf_times(nc, "time");
  if (f.times.empty()) nc.fail("dimension 'time' is empty");
  for (std::size_t k = 1; k < f.times.size(); ++k)
    if (!(f.times[k] > f.times[k - 1])) nc.fail("variable 'time' is not strictly increasing");
  const std::size_t n = f.grid.size(), nt = f.times.size();
  f.u_mps = nc.read_floats("u");
  f.v_mps = nc.read_floats("v");
  if (nc.has_var("obstacle")) {
    check_dims(nc, "obstacle", true);
    std::vector<std::uint8_t> m = nc.read_bytes("obstacle");
    if (m.size() == n) {  // a static mask holds at every time
      f.obstacle.resize(n * nt);
      for (std::size_t k = 0; k < nt; ++k) std::copy(m.begin(), m.end(), f.obstacle.begin() + k * n);
    } else {
      f.obstacle = std::move(m);
    }
    for (auto& o : f.obstacle) o = o != 0;
  } else {
    f.obstacle.assign(n * nt, 0);
  }
  // The obstacles' true boundary, when the file has it: the flags then follow from it.
  if (nc.has_var("water_clearance")) {
    check_dims(nc, "water_clearance", true);
    std::vector<float> c = nc.read_floats("water_clearance");
    for (const float v : c)
      if (!std::isfinite(v)) nc.fail("variable 'water_clearance' holds a value that is not a finite distance (m)");
    if (c.size() == n) {
      f.clearance_m.resize(n * nt);
      for (std::size_t k = 0; k < nt; ++k) std::copy(c.begin(), c.end(), f.clearance_m.begin() + k * n);
    } else {
      f.clearance_m = std::move(c);
    }
  }
  if (flipped) {
    flip_rows(f.u_mps, f.grid);
    flip_rows(f.v_mps, f.grid);
    flip_rows(f.obstacle, f.grid);
    if (!f.clearance_m.empty()) flip_rows(f.clearance_m, f.grid);
  }
  f.flags_from_clearance();
  // Currents on obstacles are never used; in water they must be numbers.
  for (std::size_t p = 0; p < n * nt; ++p) {
    if (f.obstacle[p]) {
      if (!std::isfinite(f.u_mps[p])) f.u_mps[p] = 0;
      if (!std::isfinite(f.v_mps[p])) f.v_mps[p] = 0;
      continue;
    }
    if (!std::isfinite(f.u_mps[p]) || !std::isfinite(f.v_mps[p]) || std::fabs(f.u_mps[p]) > 1e3 ||
        std::fabs(f.v_mps[p]) > 1e3) {
      const std::size_t k = p / n, q = p % n;
      const int i = static_cast<int>(q % f.grid.nx), j = static_cast<int>(q / f.grid.nx);
      nc.fail("variable '" + std::string(std::isfinite(f.u_mps[p]) ? "v" : "u") +
              "' is not a finite current (m/s) at a water cell (time " + format_iso8601(f.times[k]) +
              ", x = " + std::to_string(f.grid.x(i)) + " m, y = " + std::to_string(f.grid.y(j)) +
              " m); mark such cells in 'obstacle' or fill them");
    }
  }
  return f;
}

void write_flow(const fs::path& path, const FlowField& f, const Provenance& prov,
                std::optional<UtcSeconds> window_start) {
  AtomicOutput out(path);
  {
    NcFile nc = NcFile::create(out.temporary());
    Provenance p = prov;
    if (p.title.empty()) p.title = "tideplan current field on the Cartesian space-time grid";
    write_global_attributes(nc, p);
    if (window_start) nc.put_att("", "window_start", format_iso8601(*window_start));
    define_time_axis(nc, "time", f.times.size(), "forecast time");
    define_plane_axes(nc, f.grid, f.crs_wkt);
    nc.define_var("u", NC_FLOAT, {"time", "y", "x"}, true);
    nc.put_att("u", "standard_name", "sea_water_x_velocity");
    nc.put_att("u", "long_name", "current along the projected x axis (east)");
    nc.put_att("u", "units", "m s-1");
    attach_grid_mapping(nc, "u");
    nc.define_var("v", NC_FLOAT, {"time", "y", "x"}, true);
    nc.put_att("v", "standard_name", "sea_water_y_velocity");
    nc.put_att("v", "long_name", "current along the projected y axis (north)");
    nc.put_att("v", "units", "m s-1");
    attach_grid_mapping(nc, "v");
    nc.define_var("obstacle", NC_UBYTE, {"time", "y", "x"}, true);
    nc.put_att("obstacle", "long_name", "cell closed to the vehicle (land, dry, too shallow, excluded)");
    nc.put_att("obstacle", "flag_meanings", "water obstacle");
    nc.put_att_typed("obstacle", "flag_values", NC_UBYTE, {0, 1});
    attach_grid_mapping(nc, "obstacle");
    if (!f.clearance_m.empty()) {
      nc.define_var("water_clearance", NC_FLOAT, {"time", "y", "x"}, true);
      nc.put_att("water_clearance", "long_name",
                 "signed distance to the boundary of the obstacles, positive in water (its zero is the shoreline)");
      nc.put_att("water_clearance", "units", "m");
      attach_grid_mapping(nc, "water_clearance");
    }
    nc.end_definitions();
    nc.write("time", f.times.data());
    write_plane_axes(nc, f.grid);
    nc.write("u", f.u_mps.data());
    nc.write("v", f.v_mps.data());
    nc.write("obstacle", f.obstacle.data());
    if (!f.clearance_m.empty()) nc.write("water_clearance", f.clearance_m.data());
    nc.close();
  }
  out.commit();
}

std::optional<UtcSeconds> read_flow_window_start(const fs::path& path) {
  const NcFile nc = NcFile::open(path);
  if (const auto s = nc.text_att("", "window_start")) return parse_iso8601(*s);
  return std::nullopt;
}

}  // namespace tideplan
