#include "io/artefacts/artefact_common.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>

#include "core/errors.hpp"
#include "io/artefacts/cf_grid_mapping.hpp"
#include "io/cf_time.hpp"
#include "tideplan/version.hpp"

namespace tideplan {

void write_global_attributes(NcFile& nc, const Provenance& p) {
  nc.put_att("", "Conventions", "CF-1.8");
  nc.put_att("", "title", p.title);
  nc.put_att("", "institution", "tideplan");
  nc.put_att("", "source", std::string("tideplan ") + kVersion + " (commit " + kGitCommit + ")");
  nc.put_att("", "history", format_iso8601(double(std::time(nullptr))) + " " + p.stage + " --scenario " + p.scenario);
  nc.put_att("", "tideplan_stage", p.stage);
  nc.put_att("", "tideplan_scenario", p.scenario);
  nc.put_att("", "tideplan_version", kVersion);
}

void define_plane_axes(NcFile& nc, const PlaneGrid& g, const std::string& crs_wkt) {
  nc.define_dim("y", g.ny);
  nc.define_dim("x", g.nx);
  nc.define_var("x", NC_DOUBLE, {"x"});
  nc.put_att("x", "standard_name", "projection_x_coordinate");
  nc.put_att("x", "long_name", "x coordinate of projection (east)");
  nc.put_att("x", "units", "m");
  nc.put_att("x", "axis", "X");
  nc.define_var("y", NC_DOUBLE, {"y"});
  nc.put_att("y", "standard_name", "projection_y_coordinate");
  nc.put_att("y", "long_name", "y coordinate of projection (north)");
  nc.put_att("y", "units", "m");
  nc.put_att("y", "axis", "Y");
  nc.define_var("crs", NC_INT, {});
  nc.put_att("crs", "long_name", "coordinate reference system");
  if (!crs_wkt.empty()) {
    nc.put_att("crs", "crs_wkt", crs_wkt);
    nc.put_att("crs", "spatial_ref", crs_wkt);
    put_cf_grid_mapping(nc, "crs", crs_wkt);
  }
  // GDAL's order: x origin, x step, 0, y origin, 0, y step of the cell corners.
  nc.put_att("crs", "GeoTransform",
             std::to_string(g.x0_m - 0.5 * g.dx_m) + " " + std::to_string(g.dx_m) + " 0 " +
                 std::to_string(g.y0_m - 0.5 * g.dy_m) + " 0 " + std::to_string(g.dy_m));
}

void write_plane_axes(NcFile& nc, const PlaneGrid& g) {
  std::vector<double> xs(g.nx), ys(g.ny);
  for (int i = 0; i < g.nx; ++i) xs[i] = g.x(i);
  for (int j = 0; j < g.ny; ++j) ys[j] = g.y(j);
  nc.write("x", xs.data());
  nc.write("y", ys.data());
  const int zero = 0;
  nc.write("crs", &zero);
}

void attach_grid_mapping(NcFile& nc, const std::string& var) { nc.put_att(var, "grid_mapping", "crs"); }

void define_time_axis(NcFile& nc, const std::string& name, std::size_t length, const std::string& long_name) {
  nc.define_dim(name, length);
  nc.define_var(name, NC_DOUBLE, {name});
  nc.put_att(name, "standard_name", "time");
  nc.put_att(name, "long_name", long_name);
  nc.put_att(name, "units", kArtefactTimeUnits);
  nc.put_att(name, "calendar", "standard");
  nc.put_att(name, "axis", "T");
}

namespace {
// A regular axis: first value, step; InputError when irregular.
void regular_axis(const NcFile& nc, const std::string& name, double& first, double& step, int& n, bool& reversed) {
  const std::vector<double> v = nc.read_doubles(name);
  if (v.size() < 2) nc.fail("coordinate '" + name + "' needs at least 2 values");
  for (double a : v)
    if (!std::isfinite(a)) nc.fail("coordinate '" + name + "' has non-finite values");
  double d = (v.back() - v.front()) / double(v.size() - 1);
  if (d == 0) nc.fail("coordinate '" + name + "' is constant");
  for (std::size_t k = 1; k < v.size(); ++k)
    if (std::fabs((v[k] - v[k - 1]) - d) > 1e-6 * std::fabs(d) + 1e-6)
      nc.fail("coordinate '" + name + "' is not regularly spaced (expected a Cartesian grid)");
  reversed = d < 0;
  n = static_cast<int>(v.size());
  first = reversed ? v.back() : v.front();
  step = std::fabs(d);
}
}  // namespace

PlaneGrid read_plane_axes(const NcFile& nc, bool& y_flipped, std::string& crs_wkt, const std::string& data_var) {
  PlaneGrid g;
  bool x_reversed = false;
  regular_axis(nc, "x", g.x0_m, g.dx_m, g.nx, x_reversed);
  if (x_reversed) nc.fail("coordinate 'x' decreases (expected west to east)");
  regular_axis(nc, "y", g.y0_m, g.dy_m, g.ny, y_flipped);
  crs_wkt.clear();
  std::string mapping = nc.text_att(data_var, "grid_mapping").value_or("crs");
  if (nc.has_var(mapping)) {
    if (auto w = nc.text_att(mapping, "crs_wkt")) crs_wkt = *w;
    else if (auto s = nc.text_att(mapping, "spatial_ref")) crs_wkt = *s;
  }
  return g;
}

double required_global_number(const NcFile& nc, const std::string& att) {
  const auto v = nc.number_att("", att);
  if (!v) nc.fail("missing global attribute '" + att + "'");
  return *v;
}

void put_target_attributes(NcFile& nc, const TargetDisc& target) {
  nc.put_att("", "target_x_m", target.x_m);
  nc.put_att("", "target_y_m", target.y_m);
  nc.put_att("", "target_radius_m", target.radius_m);
}

TargetDisc read_target_attributes(const NcFile& nc) {
  return {required_global_number(nc, "target_x_m"), required_global_number(nc, "target_y_m"),
          required_global_number(nc, "target_radius_m")};
}

void put_text(NcFile& nc, const std::string& var, const std::vector<std::string>& names, std::size_t width) {
  std::vector<char> buf(names.size() * width, '\0');
  for (std::size_t k = 0; k < names.size(); ++k) std::copy(names[k].begin(), names[k].end(), &buf[k * width]);
  nc.check(nc_put_var_text(nc.id(), nc.var(var), buf.data()), "writing '" + var + "'");
}

std::vector<std::string> get_text(const NcFile& nc, const std::string& var) {
  const auto shape = nc.var_shape(var);
  if (shape.size() != 2) nc.fail("variable '" + var + "' must be (item, strlen) characters");
  std::vector<char> buf(shape[0] * shape[1]);
  nc.check(nc_get_var_text(nc.id(), nc.var(var), buf.data()), "reading '" + var + "'", true);
  std::vector<std::string> out;
  for (std::size_t k = 0; k < shape[0]; ++k) {
    const char* s = &buf[k * shape[1]];
    out.emplace_back(s, std::find(s, s + shape[1], '\0'));
  }
  return out;
}

std::size_t max_name(const std::vector<std::string>& names) {
  std::size_t w = 1;
  for (const auto& n : names) w = std::max(w, n.size());
  return w;
}

}  // namespace tideplan
