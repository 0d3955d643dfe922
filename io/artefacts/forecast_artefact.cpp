#include "io/artefacts/forecast_artefact.hpp"

#include <cmath>
#include <limits>

#include "core/errors.hpp"
#include "io/atomic_output.hpp"
#include "io/cf_time.hpp"
#include "io/readers/cf_variable.hpp"
#include "io/readers/model_file.hpp"

namespace fs = std::filesystem;

namespace tideplan {
namespace {

constexpr float kFill = NC_FILL_FLOAT;  // netCDF's default, so CF readers agree without the attribute too

void put_float_fill(NcFile& nc, const std::string& name) {
  const float fill = kFill;
  nc.check(nc_put_att_float(nc.id(), nc.var(name), "_FillValue", NC_FLOAT, 1, &fill), "attribute '_FillValue'");
}

void define_field(NcFile& nc, const std::string& name, const std::vector<std::string>& dims,
                  const std::string& standard_name, const std::string& long_name, const std::string& units) {
  nc.define_var(name, NC_FLOAT, dims);
  if (!standard_name.empty()) nc.put_att(name, "standard_name", standard_name);
  nc.put_att(name, "long_name", long_name);
  nc.put_att(name, "units", units);
  nc.put_att(name, "coordinates", "lat lon");
  put_float_fill(nc, name);
}

}  // namespace

void write_forecast(const fs::path& path, const ForecastArtefact& a, const Provenance& prov) {
  const ModelForecast& f = a.forecast;
  const std::size_t n = f.grid.size(), nt = f.times.size();
  AtomicOutput out(path);
  {
    NcFile nc = NcFile::create(out.temporary());
    int previous_mode;
    nc.check(nc_set_fill(nc.id(), NC_NOFILL, &previous_mode), "fill mode");  // every value is written
    Provenance p = prov;
    if (p.title.empty()) p.title = "tideplan model forecast on the model grid (CF quantities)";
    write_global_attributes(nc, p);
    nc.put_att("", "tideplan_layout", f.layout);
    std::string sources;
    for (const auto& s : f.sources) sources += (sources.empty() ? "" : "\n") + s;
    nc.put_att("", "tideplan_sources", sources);
    if (f.synthetic) nc.put_att("", "comment", "synthetic forecast (a source file says it is synthetic)");
    if (a.window_start) nc.put_att("", "window_start", format_iso8601(*a.window_start));
    define_time_axis(nc, "time", nt, "forecast time");
    nc.define_dim("row", f.grid.rows);
    nc.define_dim("col", f.grid.cols);
    nc.define_var("lon", NC_DOUBLE, {"row", "col"});
    nc.put_att("lon", "standard_name", "longitude");
    nc.put_att("lon", "units", "degrees_east");
    nc.define_var("lat", NC_DOUBLE, {"row", "col"});
    nc.put_att("lat", "standard_name", "latitude");
    nc.put_att("lat", "units", "degrees_north");
    nc.define_var("in_domain", NC_UBYTE, {"row", "col"});
    nc.put_att("in_domain", "long_name", "model cell (water at least sometimes)");
    nc.put_att("in_domain", "coordinates", "lat lon");
    nc.put_att_typed("in_domain", "flag_values", NC_UBYTE, {0, 1});
    nc.put_att("in_domain", "flag_meanings", "outside_model model_cell");
    const std::vector<std::string> field{"time", "row", "col"};
    define_field(nc, "eastward_velocity", field, "eastward_sea_water_velocity", "current towards true east", "m s-1");
    define_field(nc, "northward_velocity", field, "northward_sea_water_velocity", "current towards true north", "m s-1");
    if (!f.state.water_level_m.empty())
      define_field(nc, "water_level", field, "sea_surface_height", "water level above the model's reference", "m");
    if (!f.grid.bed_depth_m.empty())
      define_field(nc, "bed_depth", {"row", "col"}, "sea_floor_depth_below_geoid",
                   "bed depth below the model's reference (positive down)", "m");
    nc.define_var("wet", NC_UBYTE, field);
    nc.put_att("wet", "long_name", "wet cell (water that flows)");
    nc.put_att("wet", "coordinates", "lat lon");
    nc.put_att_typed("wet", "flag_values", NC_UBYTE, {0, 1});
    nc.put_att("wet", "flag_meanings", "dry wet");
    nc.end_definitions();
    nc.write("time", f.times.data());
    nc.write("lon", f.grid.lon_deg.data());
    nc.write("lat", f.grid.lat_deg.data());
    nc.write("in_domain", f.grid.in_domain.data());
    // Currents where the cell is dry are missing data, not zero; masked a time at a time, so
    // that writing needs no second copy of the fields.
    std::vector<float> buf(n);
    auto write_masked = [&](const std::string& var, const std::vector<float>& src) {
      for (std::size_t k = 0; k < nt; ++k) {
        for (std::size_t p = 0, q = k * n; p < n; ++p, ++q) buf[p] = f.state.wet[q] && std::isfinite(src[q]) ? src[q] : kFill;
        nc.write_slab(var, {k, 0, 0}, {1, std::size_t(f.grid.rows), std::size_t(f.grid.cols)}, buf.data());
      }
    };
    write_masked("eastward_velocity", f.state.east_mps);
    write_masked("northward_velocity", f.state.north_mps);
    if (!f.state.water_level_m.empty()) write_masked("water_level", f.state.water_level_m);
    if (!f.grid.bed_depth_m.empty()) {
      std::vector<float> d(f.grid.bed_depth_m);
      for (auto& x : d)
        if (!std::isfinite(x)) x = kFill;
      nc.write("bed_depth", d.data());
    }
    nc.write("wet", f.state.wet.data());
    nc.close();
  }
  out.commit();
}

ForecastArtefact read_forecast(const fs::path& path) {
  const NcFile nc = NcFile::open(path);
  ForecastArtefact a;
  ModelForecast& f = a.forecast;
  f.layout = nc.text_att("", "tideplan_layout").value_or("");
  if (const auto s = nc.text_att("", "tideplan_sources")) f.sources.push_back(*s);
  f.synthetic = says_synthetic(nc);
  if (const auto w = nc.text_att("", "window_start")) {
    a.window_start = parse_iso8601(*w);
    if (!a.window_start) nc.fail("global attribute 'window_start' is not an ISO 8601 time: " + *w);
  }
  f.times = read_model_times(nc, "time");
  const std::size_t nr = nc.dim_length("row"), ncol = nc.dim_length("col"), nt = f.times.size();
  f.grid.rows = static_cast<int>(nr);
  f.grid.cols = static_cast<int>(ncol);
  const std::string plane = "(row, col) = " + shape_text({nr, ncol});
  const std::string field = "(time, row, col) = " + shape_text({nt, nr, ncol});
  for (const char* v : {"lon", "lat", "in_domain"}) require_shape(nc, v, {nr, ncol}, plane);
  for (const char* v : {"eastward_velocity", "northward_velocity", "wet"}) require_shape(nc, v, {nt, nr, ncol}, field);
  f.grid.lon_deg = read_cf_doubles(nc, "lon");
  f.grid.lat_deg = read_cf_doubles(nc, "lat");
  require_geographic(nc, "lon", "lat", f.grid.lon_deg, f.grid.lat_deg);
  f.grid.in_domain = nc.read_bytes("in_domain");
  f.state.wet = nc.read_bytes("wet");
  f.state.east_mps = read_cf_floats(nc, "eastward_velocity");
  f.state.north_mps = read_cf_floats(nc, "northward_velocity");
  if (nc.has_var("water_level")) {
    require_shape(nc, "water_level", {nt, nr, ncol}, field);
    f.state.water_level_m = read_cf_floats(nc, "water_level");
  }
  if (nc.has_var("bed_depth")) {
    require_shape(nc, "bed_depth", {nr, ncol}, plane);
    f.grid.bed_depth_m = read_cf_floats(nc, "bed_depth");
  }
  for (std::size_t p = 0; p < f.state.wet.size(); ++p) {
    if (!f.state.wet[p]) {
      f.state.east_mps[p] = f.state.north_mps[p] = 0;
      if (!f.state.water_level_m.empty()) f.state.water_level_m[p] = 0;
      continue;
    }
    if (!std::isfinite(f.state.east_mps[p]) || !std::isfinite(f.state.north_mps[p]))
      nc.fail("variables 'eastward_velocity'/'northward_velocity' hold no value at a wet cell (" +
              cell_text(f.times[p / f.grid.size()], int(p % f.grid.size()) / f.grid.cols,
                        int(p % f.grid.size()) % f.grid.cols) + ")");
  }
  return a;
}

}  // namespace tideplan
