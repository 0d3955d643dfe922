#include "io/readers/delft3d_reader.hpp"

#include <cmath>

#include "core/grid/c_grid.hpp"
#include "core/errors.hpp"
#include "core/parallel_times.hpp"
#include "io/readers/model_file_reader.hpp"

namespace tideplan {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

class Delft3dReader final : public ModelFileReader {
 public:
  Delft3dReader(const std::filesystem::path& path, const ForecastSpec& spec)
      : ModelFileReader(path, "delft3d",
                        {{"time", "time"}, {"lon", "XZ"}, {"lat", "YZ"}, {"angle", "ALFAS"}, {"active", "KCS"},
                         {"u", "U1"}, {"v", "V1"}, {"wet_u", "KFU"}, {"wet_v", "KFV"}, {"water_level", "S1"},
                         {"depth", "DPS0"}, {"layer_thickness", "THICK"}},
                        spec) {
    times_ = read_model_times(file_, names_["time"]);
    const auto shape = file_.var_shape(names_["lon"]);
    if (shape.size() != 2) file_.fail("variable '" + names_["lon"] + "' must be 2-D (N, M)");
    grid_.rows = static_cast<int>(shape[0]);
    grid_.cols = static_cast<int>(shape[1]);
    const std::size_t nt = times_.size(), nr = shape[0], nc = shape[1];
    const std::string plane = "(N, M) = " + shape_text({nr, nc}) + " like " + names_["lon"];
    for (const char* q : {"lat", "angle", "active"}) require_shape(file_, names_[q], {nr, nc}, plane);
    for (const char* q : {"wet_u", "wet_v", "water_level"})
      require_shape(file_, names_[q], {nt, nr, nc}, "(time, N, M) = " + shape_text({nt, nr, nc}));
    const auto ushape = file_.var_shape(names_["u"]);
    layers_ = ushape.size() == 4 ? ushape[1] : 1;
    const std::vector<std::size_t> uexpect = ushape.size() == 4 ? std::vector<std::size_t>{nt, layers_, nr, nc}
                                                                : std::vector<std::size_t>{nt, nr, nc};
    const std::string utext = ushape.size() == 4 ? "(time, KMAXOUT_RESTR, N, M) = " + shape_text(uexpect)
                                                 : "(time, N, M) = " + shape_text(uexpect);
    require_shape(file_, names_["u"], uexpect, utext);
    require_shape(file_, names_["v"], uexpect, utext);
    read_static(nr, nc, spec.crs);
    read_layer_fractions();
  }

  std::vector<float> water_level_series(std::size_t cell) const override {
    return cell_series(names_["water_level"], cell);
  }

  void read(std::size_t first, std::size_t count, ModelState& out) const override {
    const std::size_t nr = grid_.rows, nc = grid_.cols, n = nr * nc, K = layers_;
    const bool layered = file_.var_shape(names_["u"]).size() == 4;
    const std::vector<std::size_t> start = layered ? std::vector<std::size_t>{first, 0, 0, 0}
                                                   : std::vector<std::size_t>{first, 0, 0};
    const std::vector<std::size_t> cnt = layered ? std::vector<std::size_t>{count, K, nr, nc}
                                                 : std::vector<std::size_t>{count, nr, nc};
    const auto U = read_cf_floats(file_, names_["u"], start, cnt);
    const auto V = read_cf_floats(file_, names_["v"], start, cnt);
    const auto KFU = read_cf_floats(file_, names_["wet_u"], {first, 0, 0}, {count, nr, nc});
    const auto KFV = read_cf_floats(file_, names_["wet_v"], {first, 0, 0}, {count, nr, nc});
    const auto S1 = read_cf_floats(file_, names_["water_level"], {first, 0, 0}, {count, nr, nc});
    const std::size_t base = out.append_times(count, n);
    parallel_times(count, [&](std::size_t k) {
      std::vector<double> w(K);
      const UtcSeconds t = times_[first + k];
      const float* kfu = &KFU[k * n];
      const float* kfv = &KFV[k * n];
      const float* s1 = &S1[k * n];
      auto face_open = [](float flag) { return flag == 1.0f; };
      // Layer weights per cell, then the chosen layer's velocity on each face.
      auto face = [&](const std::vector<float>& F, const float* flags, int r, int c, const char* var) {
        FaceVelocity f;
        if (r < 0 || c < 0 || r >= grid_.rows || c >= grid_.cols) return f;
        const std::size_t p = grid_.index(r, c);
        if (!face_open(flags[p])) return f;
        f.wet = true;
        double value = 0;
        const double depth = grid_.bed_depth_m.empty() ? 0 : grid_.bed_depth_m[p] + s1[p];
        layer_weights(layer_, fractions_.data(), static_cast<int>(K), depth, w.data());
        for (std::size_t l = 0; l < K; ++l) {
          if (w[l] == 0) continue;
          const float x = F[(k * K + l) * n + p];
          if (!std::isfinite(x))
            file_.fail("variable '" + names_[var] + "' holds no value (fill or NaN) at a wet " +
                       (var[0] == 'u' ? "u" : "v") + "-point (" + names_[var[0] == 'u' ? "wet_u" : "wet_v"] +
                       " = 1): " + cell_text(t, r, c, "n", "m") + ", layer " + std::to_string(l));
          value += w[l] * x;
        }
        f.value = static_cast<float>(value);
        return f;
      };
      for (int r = 0; r < grid_.rows; ++r)
        for (int c = 0; c < grid_.cols; ++c) {
          const std::size_t p = grid_.index(r, c), q = base + k * n + p;
          if (!grid_.in_domain[p]) continue;
          float u = 0, v = 0;
          const bool wu = centre_velocity(face(U, kfu, r, c - 1, "u"), face(U, kfu, r, c, "u"), u);
          const bool wv = centre_velocity(face(V, kfv, r - 1, c, "v"), face(V, kfv, r, c, "v"), v);
          if (!wu && !wv) continue;  // all four faces closed: a dry cell
          if (!std::isfinite(s1[p]))
            file_.fail("variable '" + names_["water_level"] + "' holds no value (fill or NaN) at a wet cell: " +
                       cell_text(t, r, c, "n", "m"));
          grid_to_east_north(grid_axes_[p], u, v, out.east_mps[q], out.north_mps[q]);
          out.water_level_m[q] = s1[p];
          out.wet[q] = 1;
        }
    });
  }

 private:
  void read_static(std::size_t nr, std::size_t nc, const std::string& model_crs) {
    grid_.lon_deg = read_cf_doubles(file_, names_["lon"]);
    grid_.lat_deg = read_cf_doubles(file_, names_["lat"]);
    const auto kcs = read_cf_doubles(file_, names_["active"]);
    const auto alfas = read_cf_doubles(file_, names_["angle"]);
    grid_.in_domain.assign(nr * nc, 0);
    for (std::size_t p = 0; p < nr * nc; ++p) {
      const bool active = std::isfinite(kcs[p]) && kcs[p] != 0;
      // Delft3D writes 0, 0 as the position of cells outside the grid.
      if (!active && grid_.lon_deg[p] == 0 && grid_.lat_deg[p] == 0)
        grid_.lon_deg[p] = grid_.lat_deg[p] = std::nan("");
      if (active && !(std::isfinite(grid_.lon_deg[p]) && std::isfinite(grid_.lat_deg[p])))
        file_.fail("variables '" + names_["lon"] + "'/'" + names_["lat"] + "' hold no position at an active cell (" +
                   names_["active"] + " != 0): n " + std::to_string(p / nc) + ", m " + std::to_string(p % nc));
      if (active && !std::isfinite(alfas[p]))
        file_.fail("variable '" + names_["angle"] + "' holds no value at an active cell: n " +
                   std::to_string(p / nc) + ", m " + std::to_string(p % nc));
      grid_.in_domain[p] = active;
    }
    std::vector<double> alfas_rad(alfas);
    for (double& a : alfas_rad) a *= kDegree;
    model_positions_to_geographic(file_, names_["lon"], names_["lat"], model_crs, grid_.lon_deg, grid_.lat_deg,
                                  alfas_rad);
    grid_axes_ = grid_axes(alfas_rad);
    std::string depth = names_["depth"];
    if (!file_.has_var(depth) && !names_.overridden("depth") && file_.has_var("DPS")) depth = "DPS";
    if (!file_.has_var(depth)) return;  // no bed depth: vehicle.min_depth_m cannot apply
    const auto dshape = file_.var_shape(depth);
    std::vector<double> d;
    if (dshape.size() == 3 && dshape[1] == nr && dshape[2] == nc) {
      d = read_cf_doubles(file_, depth, {0, 0, 0}, {1, nr, nc});  // DPS(time, N, M): bed at the first time
    } else {
      require_shape(file_, depth, {nr, nc}, "(N, M) = " + shape_text({nr, nc}));
      d = read_cf_doubles(file_, depth);
    }
    grid_.bed_depth_m.assign(d.begin(), d.end());
    for (std::size_t p = 0; p < nr * nc; ++p)
      if (grid_.in_domain[p] && !std::isfinite(d[p]))
        file_.fail("variable '" + depth + "' holds no value at an active cell: n " + std::to_string(p / nc) +
                   ", m " + std::to_string(p % nc));
  }

  void read_layer_fractions() {
    fractions_.assign(layers_, 1.0 / double(layers_));
    const std::string& thick = names_["layer_thickness"];
    if (layers_ > 1 && file_.has_var(thick)) {
      require_shape(file_, thick, {layers_}, "(KMAXOUT_RESTR) = (" + std::to_string(layers_) + ")");
      fractions_ = read_cf_doubles(file_, thick);
    }
    if (layer_.kind == CurrentLayer::Kind::depth && layers_ > 1 && grid_.bed_depth_m.empty())
      file_.fail("forecast.current_layer is a depth, but the file has no bed depth ('" + names_["depth"] + "')");
  }

  std::vector<GridAxes> grid_axes_;
  std::size_t layers_ = 1;
  std::vector<double> fractions_;
};

}  // namespace

std::unique_ptr<ForecastReader> open_delft3d(const std::filesystem::path& file, const ForecastSpec& spec) {
  return std::make_unique<Delft3dReader>(file, spec);
}

}  // namespace tideplan
