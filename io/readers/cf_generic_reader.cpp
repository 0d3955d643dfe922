#include "io/readers/cf_generic_reader.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>

#include "core/grid/c_grid.hpp"
#include "core/errors.hpp"
#include "core/parallel_times.hpp"
#include "io/readers/model_file_reader.hpp"

namespace tideplan {
namespace {

const std::vector<std::string> kLevelNames = {"sea_surface_height", "sea_surface_elevation", "sea_surface_height_above_geoid",
                                              "sea_surface_height_above_mean_sea_level"};
const std::vector<std::string> kDepthNames = {"sea_floor_depth_below_geoid", "sea_floor_depth",
                                              "model_sea_floor_depth_below_geoid", "sea_floor_depth_below_mean_sea_level"};

class CfGenericReader final : public ModelFileReader {
 public:
  CfGenericReader(const std::filesystem::path& path, const ForecastSpec& spec)
      : ModelFileReader(path, "cf",
                        {{"time", ""}, {"lon", ""}, {"lat", ""}, {"u", ""}, {"v", ""}, {"angle", ""},
                         {"water_level", ""}, {"depth", ""}, {"mask", ""}},
                        spec) {
    find_currents();
    auto dims = file_.var_dims(u_);
    // An ensemble in one file: a leading realization dimension, of which one member is read
    // (forecast.realization; docs/ensembles.md).
    if (dims.size() >= 4 && realization_dimension(dims[0])) {
      const std::size_t members = file_.dim_length(dims[0]);
      if (spec.realization >= members)
        file_.fail("variable '" + u_ + "' has " + std::to_string(members) + " realizations along '" + dims[0] +
                   "' (expected at least " + std::to_string(spec.realization + 1) + ": ensemble.members)");
      realization_ = spec.realization;
      has_realization_ = true;
      dims.erase(dims.begin());
    }
    if (dims.size() != 3 && dims.size() != 4)
      file_.fail("variable '" + u_ + "' must have dimensions ([realization,] time, y, x) or ([realization,] time, depth, y, x)");
    const std::size_t nt = file_.dim_length(dims[0]), ny = file_.dim_length(dims[dims.size() - 2]),
                      nx = file_.dim_length(dims.back());
    layers_ = dims.size() == 4 ? file_.dim_length(dims[1]) : 1;
    require_shape(file_, v_, file_.var_shape(u_), shape_text(file_.var_shape(u_)) + " like '" + u_ + "'");
    time_ = pick("time", [&](const std::string& n) { return n == dims[0] && file_.var_dims(n).size() == 1; });
    if (time_.empty()) file_.fail("no time coordinate for dimension '" + dims[0] + "' of '" + u_ + "'");
    times_ = read_model_times(file_, time_);
    if (times_.size() != nt) file_.fail("variable '" + time_ + "' does not match dimension '" + dims[0] + "'");
    grid_.rows = static_cast<int>(ny);
    grid_.cols = static_cast<int>(nx);
    read_positions(dims[dims.size() - 2], dims.back(), ny, nx, spec.crs);
    if (layers_ > 1) read_depth_axis(dims[1]);
    else weights_.assign(1, 1.0);
    if (!angle_.empty()) {
      require_shape(file_, angle_, {ny, nx}, "(y, x) = " + shape_text({ny, nx}));
      std::vector<double> angle_rad = read_cf_doubles(file_, angle_);
      const std::string units = file_.text_att(angle_, "units").value_or("degrees");
      if (units.find("rad") == std::string::npos)
        for (double& a : angle_rad) a *= M_PI / 180;
      grid_axes_ = grid_axes(angle_rad);
    }
    level_ = pick("water_level", standard_name_in(kLevelNames));
    if (!level_.empty()) {
      level_has_realization_ = has_realization_ && file_.var_dims(level_).size() == 4;
      const std::vector<std::size_t> shape = level_has_realization_
                                                 ? std::vector<std::size_t>{file_.dim_length(file_.var_dims(u_)[0]), nt, ny, nx}
                                                 : std::vector<std::size_t>{nt, ny, nx};
      require_shape(file_, level_, shape, std::string(level_has_realization_ ? "(realization, time, y, x) = " : "(time, y, x) = ") +
                                              shape_text(shape));
    }
    const std::string depth = pick("depth", standard_name_in(kDepthNames));
    if (!depth.empty()) {
      require_shape(file_, depth, {ny, nx}, "(y, x) = " + shape_text({ny, nx}));
      grid_.bed_depth_m = read_cf_floats(file_, depth);
    }
    // The model's cells: a mask when given, else where the first time holds a current.
    const std::string mask = names_["mask"];
    std::vector<double> m;
    if (!mask.empty()) {
      require_shape(file_, mask, {ny, nx}, "(y, x) = " + shape_text({ny, nx}));
      m = read_cf_doubles(file_, mask);
    }
    ModelState first;
    read(0, 1, first);
    grid_.in_domain.assign(ny * nx, 0);
    for (std::size_t p = 0; p < ny * nx; ++p)
      grid_.in_domain[p] = std::isfinite(grid_.lon_deg[p]) && (m.empty() ? first.wet[p] == 1 : m[p] == 1);
  }

  std::vector<float> water_level_series(std::size_t cell) const override {
    if (level_.empty()) file_.fail("window.start is low_tide, but the file has no sea_surface_height variable");
    if (!level_has_realization_) return cell_series(level_, cell);
    return read_cf_floats(file_, level_, {realization_, 0, cell / grid_.cols, cell % grid_.cols}, {1, times_.size(), 1, 1});
  }

  void read(std::size_t first, std::size_t count, ModelState& out) const override {
    const std::size_t ny = grid_.rows, nx = grid_.cols, n = ny * nx, K = layers_;
    const bool layered = file_.var_dims(u_).size() == (has_realization_ ? 5u : 4u);
    auto start = layered ? std::vector<std::size_t>{first, 0, 0, 0} : std::vector<std::size_t>{first, 0, 0};
    auto cnt = layered ? std::vector<std::size_t>{count, K, ny, nx} : std::vector<std::size_t>{count, ny, nx};
    std::vector<std::size_t> level_start{first, 0, 0}, level_cnt{count, ny, nx};
    if (has_realization_) start.insert(start.begin(), realization_), cnt.insert(cnt.begin(), 1);
    if (level_has_realization_) level_start.insert(level_start.begin(), realization_), level_cnt.insert(level_cnt.begin(), 1);
    const auto U = read_cf_floats(file_, u_, start, cnt), V = read_cf_floats(file_, v_, start, cnt);
    const auto L = level_.empty() ? std::vector<float>() : read_cf_floats(file_, level_, level_start, level_cnt);
    const std::size_t base = out.append_times(count, n);
    parallel_times(count, [&](std::size_t k) {
      for (std::size_t p = 0; p < n; ++p) {
        const std::size_t q = base + k * n + p;
        // The chosen layers' mean over the levels that hold water (z-levels end at the bed).
        double u = 0, v = 0, w = 0;
        for (std::size_t l = 0; l < K; ++l) {
          const float a = U[(k * K + l) * n + p], b = V[(k * K + l) * n + p];
          if (weights_[l] == 0 || !std::isfinite(a) || !std::isfinite(b)) continue;
          u += weights_[l] * a, v += weights_[l] * b, w += weights_[l];
        }
        // (in_domain is still empty while the constructor looks at the first time)
        if (!(w > 0) || (!grid_.in_domain.empty() && !grid_.in_domain[p])) continue;
        u /= w, v /= w;
        if (!L.empty() && !std::isfinite(L[k * n + p]))
          file_.fail("variable '" + level_ + "' holds no value (fill or NaN) where '" + u_ + "' has a current: " +
                     cell_text(times_[first + k], int(p / nx), int(p % nx), "y", "x"));
        if (grid_axes_.empty()) {
          out.east_mps[q] = float(u), out.north_mps[q] = float(v);
        } else {
          grid_to_east_north(grid_axes_[p], float(u), float(v), out.east_mps[q], out.north_mps[q]);
        }
        out.water_level_m[q] = L.empty() ? 0.0f : L[k * n + p];
        out.wet[q] = 1;
      }
    });
  }

 private:
  static std::function<bool(const NcFile&, const std::string&)> by_standard_name(const std::vector<std::string>& names) {
    return [names](const NcFile& f, const std::string& var) {
      const auto sn = f.text_att(var, "standard_name");
      return sn && std::find(names.begin(), names.end(), *sn) != names.end();
    };
  }
  std::function<bool(const std::string&)> standard_name_in(const std::vector<std::string>& names) const {
    auto test = by_standard_name(names);
    return [this, test](const std::string& var) { return test(file_, var); };
  }

  // The variable for a quantity: the scenario's name, else the first that `match` accepts.
  std::string pick(const std::string& quantity, const std::function<bool(const std::string&)>& match) const {
    if (names_.overridden(quantity)) {
      file_.var(names_[quantity]);  // InputError when missing
      return names_[quantity];
    }
    for (const auto& v : file_.var_names())
      if (match(v)) return v;
    return "";
  }

  // CF's realization axis (standard_name realization), or a dimension of a usual name for one.
  bool realization_dimension(const std::string& dim) const {
    if (file_.has_var(dim) && file_.text_att(dim, "standard_name").value_or("") == "realization") return true;
    return dim == "realization" || dim == "ensemble" || dim == "member" || dim == "number";
  }

  void find_currents() {
    u_ = pick("u", standard_name_in({"eastward_sea_water_velocity"}));
    v_ = pick("v", standard_name_in({"northward_sea_water_velocity"}));
    if (!u_.empty() && !v_.empty()) return;
    u_ = pick("u", standard_name_in({"sea_water_x_velocity"}));
    v_ = pick("v", standard_name_in({"sea_water_y_velocity"}));
    if (u_.empty() || v_.empty())
      file_.fail("no current found: expected variables with standard_name eastward_sea_water_velocity and "
                 "northward_sea_water_velocity (or sea_water_x_velocity and sea_water_y_velocity with a grid "
                 "angle), or forecast.variables.u and .v naming them");
    angle_ = pick("angle", [&](const std::string& n) {
      const auto sn = file_.text_att(n, "standard_name").value_or(""), ln = file_.text_att(n, "long_name").value_or("");
      return n == "angle" || sn.find("angle") != std::string::npos || ln.find("angle") != std::string::npos;
    });
    if (angle_.empty())
      file_.fail("'" + u_ + "' is a grid-relative current (sea_water_x_velocity) but no grid angle variable was "
                 "found: name it in forecast.variables.angle (degrees or radians from true east to the grid x axis)");
  }

  void read_positions(const std::string& ydim, const std::string& xdim, std::size_t ny, std::size_t nx,
                      const std::string& model_crs) {
    std::vector<std::string> candidates;
    std::istringstream coords(file_.text_att(u_, "coordinates").value_or(""));
    for (std::string w; coords >> w;)
      if (file_.has_var(w)) candidates.push_back(w);
    for (const auto& v : {xdim, ydim})
      if (file_.has_var(v)) candidates.push_back(v);
    auto is = [&](const std::string& var, const char* sn, const char* units) {
      const std::string s = file_.text_att(var, "standard_name").value_or(""), u = file_.text_att(var, "units").value_or("");
      return s == sn || (*units && u.rfind(units, 0) == 0);
    };
    auto find = [&](const char* q, const char* sn, const char* units) {
      if (names_.overridden(q)) return std::string(names_[q]);
      for (const auto& c : candidates)
        if (is(c, sn, units)) return c;
      return std::string();
    };
    std::string lon = find("lon", "longitude", "degrees_east"), lat = find("lat", "latitude", "degrees_north");
    std::string crs;
    double to_metres = 1;
    if (lon.empty() || lat.empty()) {  // a projected grid: x/y and the CRS they are in
      lon = find("lon", "projection_x_coordinate", ""), lat = find("lat", "projection_y_coordinate", "");
      if (lon.empty() || lat.empty())
        file_.fail("no longitude/latitude for '" + u_ + "': expected variables in its 'coordinates' attribute, or "
                   "coordinate variables '" + xdim + "'/'" + ydim + "', with standard_name longitude/latitude (or "
                   "projection_x_coordinate/projection_y_coordinate and a grid_mapping)");
      crs = projected_crs(model_crs);
      const std::string units = file_.text_att(lon, "units").value_or("m");
      if (units == "km") to_metres = 1000;
      else if (units != "m" && units != "metre" && units != "meter" && units != "metres" && units != "meters")
        file_.fail("variable '" + lon + "' has units '" + units + "', expected m or km");
    } else if (!model_crs.empty()) {
      file_.fail("variable '" + lon + "' is longitude in degrees, but forecast.crs (" + model_crs.substr(0, 40) +
                 ") says the positions are projected; leave forecast.crs empty for this file");
    }
    const auto lon_v = read_cf_doubles(file_, lon), lat_v = read_cf_doubles(file_, lat);
    const auto lon_dims = file_.var_dims(lon), lat_dims = file_.var_dims(lat);
    grid_.lon_deg.resize(ny * nx);
    grid_.lat_deg.resize(ny * nx);
    if (lon_dims.size() == 1 && lat_dims.size() == 1) {
      if (lon_v.size() != nx || lat_v.size() != ny)
        file_.fail("1-D '" + lon + "'/'" + lat + "' have " + std::to_string(lon_v.size()) + "/" + std::to_string(lat_v.size()) +
                   " values, expected " + std::to_string(nx) + "/" + std::to_string(ny) + " (x/y of '" + u_ + "')");
      for (std::size_t j = 0; j < ny; ++j)
        for (std::size_t i = 0; i < nx; ++i) grid_.lon_deg[j * nx + i] = lon_v[i], grid_.lat_deg[j * nx + i] = lat_v[j];
    } else {
      require_shape(file_, lon, {ny, nx}, "(y, x) = " + shape_text({ny, nx}) + " like '" + u_ + "'");
      require_shape(file_, lat, {ny, nx}, "(y, x) = " + shape_text({ny, nx}) + " like '" + u_ + "'");
      grid_.lon_deg = lon_v;
      grid_.lat_deg = lat_v;
    }
    if (crs.empty()) return;
    for (auto* v : {&grid_.lon_deg, &grid_.lat_deg})
      for (double& a : *v) a *= to_metres;
    // No angles to turn: eastward/northward currents are east/north, and a grid angle is
    // from true east by this reader's rule (docs/formats.md).
    std::vector<double> no_angles;
    model_positions_to_geographic(file_, lon, lat, crs, grid_.lon_deg, grid_.lat_deg, no_angles);
  }

  // The CRS of a projected grid: forecast.crs when set, else the WKT of the currents'
  // grid_mapping variable (CF's crs_wkt, or GDAL's spatial_ref).
  std::string projected_crs(const std::string& model_crs) const {
    if (!model_crs.empty()) return model_crs;
    const auto mapping = file_.text_att(u_, "grid_mapping");
    if (mapping && file_.has_var(*mapping))
      for (const char* att : {"crs_wkt", "spatial_ref"})
        if (const auto wkt = file_.text_att(*mapping, att)) return *wkt;
    file_.fail("'" + u_ + "' lies on projected x/y, but no CRS was found for them: expected a grid_mapping variable "
               "with a crs_wkt attribute, or forecast.crs");
  }

  // Weights of the depth levels for forecast.current_layer, from the depth axis values.
  void read_depth_axis(const std::string& zdim) {
    if (!file_.has_var(zdim)) file_.fail("no coordinate variable for the depth dimension '" + zdim + "' of '" + u_ + "'");
    std::vector<double> z = read_cf_doubles(file_, zdim);
    if (file_.text_att(zdim, "positive").value_or("down") == "up")
      for (double& d : z) d = -d;
    weights_.assign(layers_, 0);
    std::vector<std::size_t> order(layers_);
    for (std::size_t k = 0; k < layers_; ++k) order[k] = k;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return z[a] < z[b]; });
    if (layer_.kind == CurrentLayer::Kind::surface) {
      weights_[order.front()] = 1;
    } else if (layer_.kind == CurrentLayer::Kind::depth) {
      const double d = layer_.depth_m;
      if (d <= z[order.front()]) weights_[order.front()] = 1;
      else if (d >= z[order.back()]) weights_[order.back()] = 1;
      else
        for (std::size_t k = 0; k + 1 < layers_; ++k) {
          const double z0 = z[order[k]], z1 = z[order[k + 1]];
          if (d >= z0 && d <= z1) {
            weights_[order[k]] = (z1 - d) / (z1 - z0);
            weights_[order[k + 1]] = (d - z0) / (z1 - z0);
            break;
          }
        }
    } else {  // each level stands for the water half-way to its neighbours
      for (std::size_t k = 0; k < layers_; ++k) {
        const double top = k == 0 ? z[order[0]] : 0.5 * (z[order[k - 1]] + z[order[k]]);
        const double bottom = k + 1 == layers_ ? z[order[k]] : 0.5 * (z[order[k]] + z[order[k + 1]]);
        weights_[order[k]] = std::max(bottom - top, 1e-9);
      }
    }
  }

  std::string u_, v_, angle_, time_, level_;
  std::vector<GridAxes> grid_axes_;
  std::vector<double> weights_;
  std::size_t layers_ = 1;
  std::size_t realization_ = 0;
  bool has_realization_ = false, level_has_realization_ = false;
};

}  // namespace

std::unique_ptr<ForecastReader> open_cf_generic(const std::filesystem::path& file, const ForecastSpec& spec) {
  return std::make_unique<CfGenericReader>(file, spec);
}

}  // namespace tideplan
