#include "io/readers/roms_reader.hpp"

#include <cmath>

#include "core/grid/c_grid.hpp"
#include "core/errors.hpp"
#include "core/parallel_times.hpp"
#include "io/readers/model_file_reader.hpp"

namespace tideplan {
namespace {

class RomsReader final : public ModelFileReader {
 public:
  RomsReader(const std::filesystem::path& path, const ForecastSpec& spec)
      : ModelFileReader(path, "roms",
                        {{"time", "ocean_time"}, {"lon", "lon_rho"}, {"lat", "lat_rho"}, {"angle", "angle"},
                         {"mask_rho", "mask_rho"}, {"mask_u", "mask_u"}, {"mask_v", "mask_v"},
                         {"wetdry_mask_rho", "wetdry_mask_rho"}, {"wetdry_mask_u", "wetdry_mask_u"},
                         {"wetdry_mask_v", "wetdry_mask_v"}, {"u", "u"}, {"v", "v"}, {"water_level", "zeta"},
                         {"depth", "h"}, {"s_w", "s_w"}, {"Cs_w", "Cs_w"},
                         {"s_rho", "s_rho"}, {"Cs_r", "Cs_r"}, {"hc", "hc"}, {"Vtransform", "Vtransform"}},
                        spec) {
    times_ = read_model_times(file_, names_["time"]);
    const auto shape = file_.var_shape(names_["lon"]);
    if (shape.size() != 2) file_.fail("variable '" + names_["lon"] + "' must be 2-D (eta_rho, xi_rho)");
    grid_.rows = static_cast<int>(shape[0]);
    grid_.cols = static_cast<int>(shape[1]);
    const std::size_t nt = times_.size(), er = shape[0], xr = shape[1];
    const std::string rho = "(eta_rho, xi_rho) = " + shape_text({er, xr});
    require_shape(file_, names_["lat"], {er, xr}, rho);
    require_shape(file_, names_["angle"], {er, xr}, rho);
    const auto ushape = file_.var_shape(names_["u"]);
    layers_ = ushape.size() == 4 ? ushape[1] : 1;
    auto with_layers = [&](std::size_t e, std::size_t x) {
      return ushape.size() == 4 ? std::vector<std::size_t>{nt, layers_, e, x} : std::vector<std::size_t>{nt, e, x};
    };
    const std::string lay = ushape.size() == 4 ? "s_rho, " : "";
    require_shape(file_, names_["u"], with_layers(er, xr - 1),
                  "(ocean_time, " + lay + "eta_u, xi_u) = " + shape_text(with_layers(er, xr - 1)) + " (xi_u = xi_rho - 1)");
    require_shape(file_, names_["v"], with_layers(er - 1, xr),
                  "(ocean_time, " + lay + "eta_v, xi_v) = " + shape_text(with_layers(er - 1, xr)) + " (eta_v = eta_rho - 1)");
    grid_.lon_deg = read_cf_doubles(file_, names_["lon"]);
    grid_.lat_deg = read_cf_doubles(file_, names_["lat"]);
    std::vector<double> angle = read_cf_doubles(file_, names_["angle"]);
    mask_rho_ = static_mask("mask_rho", er, xr);
    mask_u_ = static_mask("mask_u", er, xr - 1);
    mask_v_ = static_mask("mask_v", er - 1, xr);
    grid_.in_domain.assign(er * xr, 0);
    for (std::size_t p = 0; p < er * xr; ++p) {
      grid_.in_domain[p] = mask_rho_[p];
      if (mask_rho_[p] && !(std::isfinite(grid_.lon_deg[p]) && std::isfinite(grid_.lat_deg[p]) && std::isfinite(angle[p])))
        file_.fail("variables '" + names_["lon"] + "', '" + names_["lat"] + "', '" + names_["angle"] +
                   "' must hold numbers at every water point (mask_rho = 1): eta " + std::to_string(p / xr) +
                   ", xi " + std::to_string(p % xr));
    }
    model_positions_to_geographic(file_, names_["lon"], names_["lat"], spec.crs, grid_.lon_deg, grid_.lat_deg, angle);
    grid_axes_ = grid_axes(angle);
    if (file_.has_var(names_["depth"])) {
      require_shape(file_, names_["depth"], {er, xr}, rho);
      const auto h = read_cf_doubles(file_, names_["depth"]);
      grid_.bed_depth_m.assign(h.begin(), h.end());
    }
    has_level_ = file_.has_var(names_["water_level"]);
    if (has_level_) require_shape(file_, names_["water_level"], {nt, er, xr}, "(ocean_time, eta_rho, xi_rho) = " + shape_text({nt, er, xr}));
    read_layer_fractions();
  }

  std::vector<float> water_level_series(std::size_t cell) const override {
    if (!has_level_) file_.fail("window.start is low_tide, but the file has no water level ('" + names_["water_level"] + "')");
    return cell_series(names_["water_level"], cell);
  }

  void read(std::size_t first, std::size_t count, ModelState& out) const override {
    const std::size_t er = grid_.rows, xr = grid_.cols, n = er * xr, K = layers_;
    const auto U = read_slab("u", first, count, er, xr - 1);
    const auto V = read_slab("v", first, count, er - 1, xr);
    const auto zeta = has_level_ ? read_cf_floats(file_, names_["water_level"], {first, 0, 0}, {count, er, xr}) : std::vector<float>();
    const auto wd_rho = wetdry("wetdry_mask_rho", first, count, er, xr);
    const auto wd_u = wetdry("wetdry_mask_u", first, count, er, xr - 1);
    const auto wd_v = wetdry("wetdry_mask_v", first, count, er - 1, xr);
    const std::size_t base = out.append_times(count, n);
    parallel_times(count, [&](std::size_t k) {
      std::vector<double> w(K);
      const UtcSeconds t = times_[first + k];
      // ROMS numbers layers from the bottom; layer_weights wants the surface first.
      auto face = [&](const std::vector<float>& F, const std::vector<std::uint8_t>& mask, const std::vector<float>& wd,
                      std::size_t rows, std::size_t cols, long r, long c, std::size_t centre, const char* var) {
        FaceVelocity f;
        if (r < 0 || c < 0 || r >= long(rows) || c >= long(cols)) return f;
        const std::size_t p = std::size_t(r) * cols + c, nf = rows * cols;
        if (!mask[p] || (!wd.empty() && wd[k * nf + p] != 1.0f)) return f;
        f.wet = true;
        const double depth = grid_.bed_depth_m.empty() ? 0 : grid_.bed_depth_m[centre] + (has_level_ ? zeta[k * n + centre] : 0.0f);
        layer_weights(layer_, &fractions_[K * centre], int(K), depth, w.data(),
                      centres_.empty() ? nullptr : &centres_[K * centre]);
        double value = 0;
        for (std::size_t l = 0; l < K; ++l) {
          if (w[l] == 0) continue;
          const float x = F[(k * K + (K - 1 - l)) * nf + p];
          if (!std::isfinite(x))
            file_.fail("variable '" + names_[var] + "' holds no value (fill or NaN) at a wet " + var +
                       "-point: " + cell_text(t, int(r), int(c), "eta", "xi") + ", s_rho " + std::to_string(K - 1 - l));
          value += w[l] * x;
        }
        f.value = static_cast<float>(value);
        return f;
      };
      for (std::size_t r = 0; r < er; ++r)
        for (std::size_t c = 0; c < xr; ++c) {
          const std::size_t p = r * xr + c, q = base + k * n + p;
          if (!grid_.in_domain[p] || (!wd_rho.empty() && wd_rho[k * n + p] != 1.0f)) continue;
          float u = 0, v = 0;
          const bool wu = centre_velocity(face(U, mask_u_, wd_u, er, xr - 1, long(r), long(c) - 1, p, "u"),
                                          face(U, mask_u_, wd_u, er, xr - 1, long(r), long(c), p, "u"), u);
          const bool wv = centre_velocity(face(V, mask_v_, wd_v, er - 1, xr, long(r) - 1, long(c), p, "v"),
                                          face(V, mask_v_, wd_v, er - 1, xr, long(r), long(c), p, "v"), v);
          if (!wu && !wv) continue;
          if (has_level_ && !std::isfinite(zeta[k * n + p]))
            file_.fail("variable '" + names_["water_level"] + "' holds no value (fill or NaN) at a wet point: " +
                       cell_text(t, int(r), int(c), "eta", "xi"));
          grid_to_east_north(grid_axes_[p], u, v, out.east_mps[q], out.north_mps[q]);
          out.water_level_m[q] = has_level_ ? zeta[k * n + p] : 0.0f;
          out.wet[q] = 1;
        }
    });
  }

 private:
  // A land/sea mask (1 = water); a missing mask_u/mask_v follows from mask_rho.
  std::vector<std::uint8_t> static_mask(const char* quantity, std::size_t rows, std::size_t cols) const {
    std::vector<std::uint8_t> m(rows * cols, 1);
    const std::string& name = names_[quantity];
    if (file_.has_var(name)) {
      require_shape(file_, name, {rows, cols}, shape_text({rows, cols}));
      const auto v = read_cf_doubles(file_, name);
      for (std::size_t p = 0; p < m.size(); ++p) m[p] = v[p] == 1.0;
    } else if (std::string(quantity) != "mask_rho") {
      const bool is_u = std::string(quantity) == "mask_u";
      for (std::size_t r = 0; r < rows; ++r)
        for (std::size_t c = 0; c < cols; ++c)
          m[r * cols + c] = mask_rho_[r * grid_.cols + c] && mask_rho_[(r + !is_u) * grid_.cols + c + is_u];
    }
    return m;
  }

  std::vector<float> read_slab(const char* q, std::size_t first, std::size_t count, std::size_t rows, std::size_t cols) const {
    if (file_.var_shape(names_[q]).size() == 4)
      return read_cf_floats(file_, names_[q], {first, 0, 0, 0}, {count, layers_, rows, cols});
    return read_cf_floats(file_, names_[q], {first, 0, 0}, {count, rows, cols});
  }

  std::vector<float> wetdry(const char* q, std::size_t first, std::size_t count, std::size_t rows, std::size_t cols) const {
    const std::string& name = names_[q];
    if (!file_.has_var(name)) return {};
    require_shape(file_, name, {times_.size(), rows, cols}, "(ocean_time, " + shape_text({rows, cols}).substr(1));
    return read_cf_floats(file_, name, {first, 0, 0}, {count, rows, cols});
  }

  // Thickness of each s-layer as a fraction of the water column, surface first, per cell:
  // from s_w and Cs_w (both ROMS transforms give fractions that do not depend on zeta).
  void read_layer_fractions() {
    const std::size_t n = grid_.size(), K = layers_;
    fractions_.assign(n * K, 1.0 / double(K));
    if (K == 1 || !file_.has_var(names_["s_w"]) || !file_.has_var(names_["Cs_w"]) || grid_.bed_depth_m.empty()) {
      if (layer_.kind == CurrentLayer::Kind::depth && K > 1 && grid_.bed_depth_m.empty())
        file_.fail("forecast.current_layer is a depth, but the file has no bed depth ('" + names_["depth"] + "')");
      return;
    }
    require_shape(file_, names_["s_w"], {K + 1}, "(s_w) = (" + std::to_string(K + 1) + ")");
    require_shape(file_, names_["Cs_w"], {K + 1}, "(s_w) = (" + std::to_string(K + 1) + ")");
    const auto s = read_cf_doubles(file_, names_["s_w"]), C = read_cf_doubles(file_, names_["Cs_w"]);
    const double hc = file_.has_var(names_["hc"]) ? read_cf_doubles(file_, names_["hc"]).at(0) : 0.0;
    const double vt = file_.has_var(names_["Vtransform"]) ? read_cf_doubles(file_, names_["Vtransform"]).at(0) : 2.0;
    if (vt != 1 && vt != 2) file_.fail("variable '" + names_["Vtransform"] + "' must be 1 or 2 (got " + std::to_string(vt) + ")");
    // The rho levels, where u and v are given: without s_rho and Cs_r, midway between w levels.
    const bool rho_levels = file_.has_var(names_["s_rho"]) && file_.has_var(names_["Cs_r"]);
    std::vector<double> sr, Cr;
    if (rho_levels) {
      require_shape(file_, names_["s_rho"], {K}, "(s_rho) = (" + std::to_string(K) + ")");
      require_shape(file_, names_["Cs_r"], {K}, "(s_rho) = (" + std::to_string(K) + ")");
      sr = read_cf_doubles(file_, names_["s_rho"]), Cr = read_cf_doubles(file_, names_["Cs_r"]);
      centres_.assign(n * K, 0.0);
    }
    // Both transforms give z = zeta + (zeta + h) S(s, C) below the surface, S in [-1, 0]: the
    // fractions of the column do not depend on zeta.
    for (std::size_t p = 0; p < n; ++p) {
      const double h = grid_.bed_depth_m[p];
      if (!(h > 0)) continue;
      auto S = [&](double sk, double Ck) { return vt == 1 ? (hc * sk + (h - hc) * Ck) / h : (hc * sk + h * Ck) / (hc + h); };
      for (std::size_t l = 0; l < K; ++l) fractions_[p * K + l] = S(s[K - l], C[K - l]) - S(s[K - 1 - l], C[K - 1 - l]);
      for (std::size_t l = 0; rho_levels && l < K; ++l) centres_[p * K + l] = -S(sr[K - 1 - l], Cr[K - 1 - l]);
    }
  }

  std::vector<GridAxes> grid_axes_;
  std::vector<std::uint8_t> mask_rho_, mask_u_, mask_v_;
  std::size_t layers_ = 1;
  std::vector<double> fractions_;
  std::vector<double> centres_;  // [cell][layer], surface first: rho levels as fractions below the surface
  bool has_level_ = false;
};

}  // namespace

std::unique_ptr<ForecastReader> open_roms(const std::filesystem::path& file, const ForecastSpec& spec) {
  return std::make_unique<RomsReader>(file, spec);
}

}  // namespace tideplan
