#pragma once
// Small model-output files of each layout, written in code for the ingest and regrid tests:
// a curvilinear grid laid out in a projected plane (uniform or rotated), an analytic current
// given in that plane, and the layout's own staggering, grid angles, masks and packing.
#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "io/readers/model_forecast.hpp"
#include "io/netcdf_file.hpp"
#include "io/geo/projection.hpp"
#include "tests/support/scenario_text.hpp"

namespace tideplan::test {

// Fixture times are seconds since this instant, 2018-09-10T00:00Z.
inline constexpr double kFixtureEpoch = 1536537600;

inline std::vector<double> every_10min(double hours) {
  std::vector<double> t;
  for (double s = 0; s <= hours * 3600 + 1e-6; s += 600) t.push_back(s);
  return t;
}

struct PlaneVector {
  double x = 0, y = 0;
};

// Centre (r, c) sits at origin + c h e_xi + r h e_eta in the plane of `crs`, e_xi at
// `rotation_deg` from the plane's x axis.
struct ModelGridSpec {
  int rows = 24, cols = 30;
  double spacing_m = 100, rotation_deg = 0;
  double origin_x = 520000, origin_y = 4260000;  // EPSG:32629, near the Sado
  std::string crs = "EPSG:32629";
};

struct ModelGeometry {
  std::vector<double> x, y, lon, lat;
  std::vector<double> alfa_rad;  // angle from true east to the xi axis, from the lon/lat of neighbours
};

inline PlaneVector grid_point(const ModelGridSpec& s, double r, double c) {
  const double a = s.rotation_deg * M_PI / 180;
  return {s.origin_x + s.spacing_m * (c * std::cos(a) - r * std::sin(a)),
          s.origin_y + s.spacing_m * (c * std::sin(a) + r * std::cos(a))};
}

// Model (row, col) coordinates of a plane point: the inverse of grid_point.
inline void model_coordinates(const ModelGridSpec& s, double x, double y, double& r, double& c) {
  const double a = s.rotation_deg * M_PI / 180, dx = x - s.origin_x, dy = y - s.origin_y;
  c = (dx * std::cos(a) + dy * std::sin(a)) / s.spacing_m;
  r = (-dx * std::sin(a) + dy * std::cos(a)) / s.spacing_m;
}

// The angle of true north in the plane at a point, from a step north (independent of
// Projection::grid_rotation_rad, which steps east).
inline double north_angle(const Projection& p, double lon, double lat) {
  double x0, y0, x1, y1;
  p.to_plane(lon, lat, x0, y0);
  p.to_plane(lon, lat + 1e-5, x1, y1);
  return std::atan2(y1 - y0, x1 - x0);
}

// East/north components of a vector given along the plane's axes, at a point.
inline PlaneVector plane_to_east_north(const Projection& p, double x, double y, PlaneVector v) {
  double lon, lat;
  p.to_geo(x, y, lon, lat);
  const double b = north_angle(p, lon, lat);
  return {v.x * std::sin(b) - v.y * std::cos(b), v.x * std::cos(b) + v.y * std::sin(b)};
}

// The plane components of a vector given east/north, at a point.
inline PlaneVector east_north_to_plane(const Projection& p, double lon, double lat, PlaneVector en) {
  const double b = north_angle(p, lon, lat);
  return {en.x * std::sin(b) + en.y * std::cos(b), -en.x * std::cos(b) + en.y * std::sin(b)};
}

inline ModelGeometry model_geometry(const ModelGridSpec& s) {
  const Projection p(s.crs);
  ModelGeometry g;
  const std::size_t n = std::size_t(s.rows) * s.cols;
  g.x.resize(n), g.y.resize(n), g.lon.resize(n), g.lat.resize(n), g.alfa_rad.resize(n);
  for (int r = 0; r < s.rows; ++r)
    for (int c = 0; c < s.cols; ++c) {
      const std::size_t k = std::size_t(r) * s.cols + c;
      const PlaneVector q = grid_point(s, r, c);
      g.x[k] = q.x, g.y[k] = q.y;
      p.to_geo(q.x, q.y, g.lon[k], g.lat[k]);
    }
  // As a model computes it: the direction of the next centre along xi, on the sphere.
  for (int r = 0; r < s.rows; ++r)
    for (int c = 0; c < s.cols; ++c) {
      const int c0 = c == 0 ? 0 : c - 1, c1 = c == s.cols - 1 ? c : c + 1;
      const std::size_t a = std::size_t(r) * s.cols + c0, b = std::size_t(r) * s.cols + c1;
      // Radii of curvature of the WGS 84 ellipsoid along the parallel and the meridian.
      const double lat = 0.5 * (g.lat[a] + g.lat[b]) * M_PI / 180, e2 = 0.00669437999014;
      const double w = 1 - e2 * std::sin(lat) * std::sin(lat);
      const double de = (g.lon[b] - g.lon[a]) * std::cos(lat) / std::sqrt(w);
      const double dn = (g.lat[b] - g.lat[a]) * (1 - e2) / (w * std::sqrt(w));
      g.alfa_rad[std::size_t(r) * s.cols + c] = std::atan2(dn, de);
    }
  return g;
}

// The component of a plane vector along a model direction `alfa` (from true east), at a point.
inline double along(const Projection& p, double x, double y, PlaneVector v, double alfa) {
  const PlaneVector en = plane_to_east_north(p, x, y, v);
  return en.x * std::cos(alfa) + en.y * std::sin(alfa);
}

using CurrentFn = std::function<PlaneVector(double t, double x, double y)>;

struct ModelFixture {
  ModelGridSpec grid;
  std::vector<double> times_s;  // in `time_units`
  std::string time_units = "seconds since 2018-09-10 00:00:00", calendar = "proleptic_gregorian";
  double seconds_per_unit = 1;
  CurrentFn current = [](double, double, double) { return PlaneVector{0.5, 0.2}; };
  std::function<double(double t)> level = [](double) { return 0.0; };
  std::function<double(int r, int c)> depth = [](int, int) { return 10.0; };
  std::function<bool(int r, int c)> land = [](int, int) { return false; };
  std::function<bool(double t, int r, int c)> dry = [](double, int, int) { return false; };
  bool pack_currents = false;  // as short integers with scale_factor, add_offset, _FillValue
  int roms_layers = 1;         // ROMS s_rho layers; the current shrinks by half a layer at a time downwards
  // ROMS s-coordinates (s_w, Cs_w, s_rho, Cs_r, hc, Vtransform) on a Song-Haidvogel stretching;
  // with them the current at each rho level is `roms_profile`(its depth below the surface, m)
  // times `current` instead of the halving above.
  struct RomsSCoordinates {
    int vtransform = 2;
    double hc = 10, theta_s = 3, theta_b = 0.4;
    // Song and Haidvogel (1994): C(s) for s in [-1, 0].
    double stretching(double s) const {
      return (1 - theta_b) * std::sinh(theta_s * s) / std::sinh(theta_s) +
             theta_b * (std::tanh(theta_s * (s + 0.5)) / (2 * std::tanh(0.5 * theta_s)) - 0.5);
    }
    // Depth below the surface of level (s, C) in a column of bed depth h and level zeta.
    double depth_m(double s, double C, double h, double zeta) const {
      const double z = vtransform == 1 ? hc * s + (h - hc) * C + zeta * (1 + (hc * s + (h - hc) * C) / h)
                                       : zeta + (zeta + h) * (hc * s + h * C) / (hc + h);
      return zeta - z;
    }
  };
  std::optional<RomsSCoordinates> roms_s;
  std::function<double(double depth_m)> roms_profile = [](double) { return 1.0; };
  bool roms_wetdry = false;    // ROMS: write wetdry_mask_rho/_u/_v from `dry` (else dry cells are not marked)
  // Delft3D: THICK, the layers' shares of the water column from the surface down (empty: a
  // 2-D run). The current in layer l (0 = surface) is 1 / (1 + l) times `current`.
  std::vector<double> delft3d_thick;
  // Delft3D on Cartesian coordinates: XZ/YZ/XCOR/YCOR in metres of `grid.crs`, and ALFAS from
  // that CRS's x axis (as such a model writes them), instead of lon/lat and true east.
  bool delft3d_metres = false;
  std::string comment = "test fixture";
};

inline void put_short_packed(NcFile& nc, const std::string& var, const std::vector<double>& v, bool pack) {
  if (!pack) {
    std::vector<float> f(v.begin(), v.end());
    for (auto& x : f)
      if (std::isnan(x)) x = NC_FILL_FLOAT;
    nc.write(var, f.data());
    return;
  }
  std::vector<short> s(v.size());
  for (std::size_t k = 0; k < v.size(); ++k)
    s[k] = std::isnan(v[k]) ? short(-32768) : short(std::lround((v[k] - 0.5) / 1e-4));
  nc.check(nc_put_var_short(nc.id(), nc.var(var), s.data()), "writing " + var);
}

inline void define_current(NcFile& nc, const std::string& var, const std::vector<std::string>& dims, bool pack) {
  nc.define_var(var, pack ? NC_SHORT : NC_FLOAT, dims);
  nc.put_att(var, "units", "m/s");
  if (pack) {
    nc.put_att(var, "scale_factor", 1e-4);
    nc.put_att(var, "add_offset", 0.5);
    const short fill = -32768;
    nc.check(nc_put_att_short(nc.id(), nc.var(var), "_FillValue", NC_SHORT, 1, &fill), "fill");
  }
}

// Delft3D-FLOW map layout as docs/formats.md and the team protocol describe it.
inline void write_delft3d(const std::string& path, const ModelFixture& f) {
  const ModelGridSpec& s = f.grid;
  const ModelGeometry g = model_geometry(s);
  const Projection p(s.crs);
  const std::size_t N = s.rows, M = s.cols, T = f.times_s.size(), n = N * M;
  const std::size_t K = f.delft3d_thick.empty() ? 1 : f.delft3d_thick.size();
  std::vector<double> U(T * K * n, std::nan("")), V(T * K * n, std::nan(""));
  std::vector<int> KFU(T * n, 0), KFV(T * n, 0), KCS(n);
  std::vector<float> S1(T * n), DPS0(n), ALFAS(n);
  for (std::size_t k = 0; k < n; ++k) {
    KCS[k] = f.land(int(k / M), int(k % M)) ? 0 : 1;
    DPS0[k] = static_cast<float>(f.depth(int(k / M), int(k % M)));
    ALFAS[k] = static_cast<float>(f.delft3d_metres ? s.rotation_deg : g.alfa_rad[k] * 180 / M_PI);
  }
  for (std::size_t t = 0; t < T; ++t) {
    const double ts = f.times_s[t] * f.seconds_per_unit;
    auto open = [&](int r, int c) { return r >= 0 && c >= 0 && r < s.rows && c < s.cols && !f.land(r, c) && !f.dry(ts, r, c); };
    for (int r = 0; r < s.rows; ++r)
      for (int c = 0; c < s.cols; ++c) {
        const std::size_t k = t * n + std::size_t(r) * M + c, q = std::size_t(r) * M + c;
        S1[k] = static_cast<float>(f.level(ts));
        if (open(r, c) && open(r, c + 1)) {
          const PlaneVector at = grid_point(s, r, c + 0.5);
          const double u = along(p, at.x, at.y, f.current(ts, at.x, at.y), g.alfa_rad[q]);
          for (std::size_t l = 0; l < K; ++l) U[(t * K + l) * n + q] = u / double(1 + l);
          KFU[k] = 1;
        }
        if (open(r, c) && open(r + 1, c)) {
          const PlaneVector at = grid_point(s, r + 0.5, c);
          const double v = along(p, at.x, at.y, f.current(ts, at.x, at.y), g.alfa_rad[q] + M_PI / 2);
          for (std::size_t l = 0; l < K; ++l) V[(t * K + l) * n + q] = v / double(1 + l);
          KFV[k] = 1;
        }
      }
  }
  NcFile nc = NcFile::create(path);
  nc.put_att("", "comment", f.comment);
  nc.define_dim("time", T);
  nc.define_dim("N", N);
  nc.define_dim("M", M);
  nc.define_dim("KMAXOUT_RESTR", K);
  nc.define_var("time", NC_DOUBLE, {"time"});
  nc.put_att("time", "units", f.time_units);
  nc.put_att("time", "calendar", f.calendar);
  if (!f.delft3d_thick.empty()) {
    nc.define_var("THICK", NC_FLOAT, {"KMAXOUT_RESTR"});
    nc.put_att("THICK", "long_name", "Fraction part of layer thickness of total water-height");
  }
  for (const char* v : {"XZ", "YZ"}) nc.define_var(v, NC_DOUBLE, {"N", "M"});
  nc.put_att("XZ", "units", f.delft3d_metres ? "m" : "degrees_east");
  nc.put_att("YZ", "units", f.delft3d_metres ? "m" : "degrees_north");
  nc.define_var("XCOR", NC_DOUBLE, {"N", "M"});
  nc.define_var("YCOR", NC_DOUBLE, {"N", "M"});
  nc.define_var("ALFAS", NC_FLOAT, {"N", "M"});
  nc.put_att("ALFAS", "units", "degrees");
  nc.define_var("KCS", NC_INT, {"N", "M"});
  define_current(nc, "U1", {"time", "KMAXOUT_RESTR", "N", "M"}, f.pack_currents);
  define_current(nc, "V1", {"time", "KMAXOUT_RESTR", "N", "M"}, f.pack_currents);
  nc.define_var("KFU", NC_INT, {"time", "N", "M"});
  nc.define_var("KFV", NC_INT, {"time", "N", "M"});
  nc.define_var("S1", NC_FLOAT, {"time", "N", "M"});
  nc.define_var("DPS0", NC_FLOAT, {"N", "M"});
  nc.end_definitions();
  nc.write("time", f.times_s.data());
  if (!f.delft3d_thick.empty()) {
    const std::vector<float> thick(f.delft3d_thick.begin(), f.delft3d_thick.end());
    nc.write("THICK", thick.data());
  }
  nc.write("XZ", f.delft3d_metres ? g.x.data() : g.lon.data());
  nc.write("YZ", f.delft3d_metres ? g.y.data() : g.lat.data());
  std::vector<double> xc(n), yc(n);
  for (std::size_t k = 0; k < n; ++k) {
    const PlaneVector q = grid_point(s, double(k / M) + 0.5, double(k % M) + 0.5);
    if (f.delft3d_metres) xc[k] = q.x, yc[k] = q.y;
    else p.to_geo(q.x, q.y, xc[k], yc[k]);
  }
  nc.write("XCOR", xc.data());
  nc.write("YCOR", yc.data());
  nc.write("ALFAS", ALFAS.data());
  nc.write("KCS", KCS.data());
  put_short_packed(nc, "U1", U, f.pack_currents);
  put_short_packed(nc, "V1", V, f.pack_currents);
  nc.write("KFU", KFU.data());
  nc.write("KFV", KFV.data());
  nc.write("S1", S1.data());
  nc.write("DPS0", DPS0.data());
  nc.close();
}

// ROMS layout: rho points at the centres, u(eta_u, xi_u) between rho (j, i) and (j, i + 1),
// v(eta_v, xi_v) between (j, i) and (j + 1, i), angle in radians, s_rho from the bottom up.
inline void write_roms(const std::string& path, const ModelFixture& f) {
  const ModelGridSpec& s = f.grid;
  const ModelGeometry g = model_geometry(f.grid);
  const Projection p(s.crs);
  const std::size_t E = s.rows, X = s.cols, T = f.times_s.size(), K = f.roms_layers, n = E * X;
  const std::size_t nu = E * (X - 1), nv = (E - 1) * X;
  std::vector<double> U(T * K * nu), V(T * K * nv), mask_rho(n), mask_u(nu), mask_v(nv), h(n), angle(n);
  std::vector<float> zeta(T * n);
  // Time-varying wet/dry masks as ROMS writes them with WET_DRY: 1 wet, 0 dry, faces wet when
  // both cells are; currents on dry faces are written as 0 (stale water the reader must ignore).
  std::vector<float> wd_rho(T * n, 1), wd_u(T * nu, 1), wd_v(T * nv, 1);
  auto wet_at = [&](std::size_t t, std::size_t j, std::size_t i) {
    return !f.land(int(j), int(i)) && !f.dry(f.times_s[t] * f.seconds_per_unit, int(j), int(i));
  };
  for (std::size_t t = 0; t < T && f.roms_wetdry; ++t) {
    for (std::size_t j = 0; j < E; ++j)
      for (std::size_t i = 0; i < X; ++i) {
        wd_rho[t * n + j * X + i] = wet_at(t, j, i);
        if (i + 1 < X) wd_u[t * nu + j * (X - 1) + i] = wet_at(t, j, i) && wet_at(t, j, i + 1);
        if (j + 1 < E) wd_v[t * nv + j * X + i] = wet_at(t, j, i) && wet_at(t, j + 1, i);
      }
  }
  for (std::size_t k = 0; k < n; ++k) {
    mask_rho[k] = f.land(int(k / X), int(k % X)) ? 0 : 1;
    h[k] = f.depth(int(k / X), int(k % X));
    angle[k] = g.alfa_rad[k];
  }
  for (std::size_t j = 0; j < E; ++j)
    for (std::size_t i = 0; i + 1 < X; ++i) mask_u[j * (X - 1) + i] = mask_rho[j * X + i] * mask_rho[j * X + i + 1];
  for (std::size_t j = 0; j + 1 < E; ++j)
    for (std::size_t i = 0; i < X; ++i) mask_v[j * X + i] = mask_rho[j * X + i] * mask_rho[(j + 1) * X + i];
  for (std::size_t t = 0; t < T; ++t) {
    const double ts = f.times_s[t] * f.seconds_per_unit;
    for (std::size_t k = 0; k < n; ++k) zeta[t * n + k] = static_cast<float>(f.level(ts));
    for (std::size_t l = 0; l < K; ++l) {
      double factor = std::pow(0.5, double(K - 1 - l));  // l = K - 1 is the surface
      if (f.roms_s) {  // uniform bed depth and level in a fixture: one depth per rho level
        const double sr = -1 + (l + 0.5) / double(K);
        factor = f.roms_profile(f.roms_s->depth_m(sr, f.roms_s->stretching(sr), f.depth(0, 0), f.level(ts)));
      }
      for (std::size_t j = 0; j < E; ++j)
        for (std::size_t i = 0; i + 1 < X; ++i) {
          const PlaneVector at = grid_point(s, double(j), i + 0.5);
          U[(t * K + l) * nu + j * (X - 1) + i] =
              !mask_u[j * (X - 1) + i] ? 1e37
              : wd_u[t * nu + j * (X - 1) + i] == 0
                  ? 0.0
                  : factor * along(p, at.x, at.y, f.current(ts, at.x, at.y), g.alfa_rad[j * X + i]);
        }
      for (std::size_t j = 0; j + 1 < E; ++j)
        for (std::size_t i = 0; i < X; ++i) {
          const PlaneVector at = grid_point(s, j + 0.5, double(i));
          V[(t * K + l) * nv + j * X + i] =
              !mask_v[j * X + i] ? 1e37
              : wd_v[t * nv + j * X + i] == 0
                  ? 0.0
                  : factor * along(p, at.x, at.y, f.current(ts, at.x, at.y), g.alfa_rad[j * X + i] + M_PI / 2);
        }
    }
  }
  NcFile nc = NcFile::create(path);
  nc.put_att("", "comment", f.comment);
  nc.define_dim("ocean_time", T);
  nc.define_dim("s_rho", K);
  nc.define_dim("eta_rho", E);
  nc.define_dim("xi_rho", X);
  nc.define_dim("eta_u", E);
  nc.define_dim("xi_u", X - 1);
  nc.define_dim("eta_v", E - 1);
  nc.define_dim("xi_v", X);
  nc.define_var("ocean_time", NC_DOUBLE, {"ocean_time"});
  nc.put_att("ocean_time", "units", f.time_units);
  nc.put_att("ocean_time", "calendar", f.calendar);
  nc.define_var("lon_rho", NC_DOUBLE, {"eta_rho", "xi_rho"});
  nc.put_att("lon_rho", "units", "degree_east");
  nc.define_var("lat_rho", NC_DOUBLE, {"eta_rho", "xi_rho"});
  nc.put_att("lat_rho", "units", "degree_north");
  nc.define_var("angle", NC_DOUBLE, {"eta_rho", "xi_rho"});
  nc.put_att("angle", "units", "radians");
  for (const char* m : {"mask_rho", "h"}) nc.define_var(m, NC_DOUBLE, {"eta_rho", "xi_rho"});
  nc.define_var("mask_u", NC_DOUBLE, {"eta_u", "xi_u"});
  nc.define_var("mask_v", NC_DOUBLE, {"eta_v", "xi_v"});
  nc.define_var("zeta", NC_FLOAT, {"ocean_time", "eta_rho", "xi_rho"});
  nc.define_var("u", NC_DOUBLE, {"ocean_time", "s_rho", "eta_u", "xi_u"});
  nc.put_att("u", "_FillValue", 1e37);
  nc.define_var("v", NC_DOUBLE, {"ocean_time", "s_rho", "eta_v", "xi_v"});
  nc.put_att("v", "_FillValue", 1e37);
  if (f.roms_s) {
    nc.define_dim("s_w", K + 1);
    nc.define_var("s_w", NC_DOUBLE, {"s_w"});
    nc.define_var("Cs_w", NC_DOUBLE, {"s_w"});
    nc.define_var("s_rho", NC_DOUBLE, {"s_rho"});
    nc.define_var("Cs_r", NC_DOUBLE, {"s_rho"});
    nc.define_var("hc", NC_DOUBLE, {});
    nc.define_var("Vtransform", NC_INT, {});
  }
  if (f.roms_wetdry) {
    nc.define_var("wetdry_mask_rho", NC_FLOAT, {"ocean_time", "eta_rho", "xi_rho"});
    nc.define_var("wetdry_mask_u", NC_FLOAT, {"ocean_time", "eta_u", "xi_u"});
    nc.define_var("wetdry_mask_v", NC_FLOAT, {"ocean_time", "eta_v", "xi_v"});
  }
  nc.end_definitions();
  nc.write("ocean_time", f.times_s.data());
  nc.write("lon_rho", g.lon.data());
  nc.write("lat_rho", g.lat.data());
  nc.write("angle", angle.data());
  nc.write("mask_rho", mask_rho.data());
  nc.write("h", h.data());
  nc.write("mask_u", mask_u.data());
  nc.write("mask_v", mask_v.data());
  nc.write("zeta", zeta.data());
  nc.write("u", U.data());
  nc.write("v", V.data());
  if (f.roms_s) {
    std::vector<double> sw(K + 1), Cw(K + 1), sr(K), Cr(K);
    for (std::size_t k = 0; k <= K; ++k) sw[k] = -1 + k / double(K), Cw[k] = f.roms_s->stretching(sw[k]);
    for (std::size_t k = 0; k < K; ++k) sr[k] = -1 + (k + 0.5) / double(K), Cr[k] = f.roms_s->stretching(sr[k]);
    nc.write("s_w", sw.data());
    nc.write("Cs_w", Cw.data());
    nc.write("s_rho", sr.data());
    nc.write("Cs_r", Cr.data());
    nc.write("hc", &f.roms_s->hc);
    nc.write("Vtransform", &f.roms_s->vtransform);
  }
  if (f.roms_wetdry) {
    nc.write("wetdry_mask_rho", wd_rho.data());
    nc.write("wetdry_mask_u", wd_u.data());
    nc.write("wetdry_mask_v", wd_v.data());
  }
  nc.close();
}

// CF layout on the fixture's curvilinear grid: 2-D lon/lat named by the `coordinates`
// attribute, eastward/northward currents at the centres (or grid-relative x/y currents with
// an angle in degrees), land as fill values, optionally packed.
struct CfOptions {
  bool grid_relative = false;
  std::vector<double> depths_m;  // a depth axis (positive down); the current shrinks by 1/(1 + depth/10)
  // Positions as 1-D projection_x/y_coordinate in metres of the grid's CRS (rotation 0 only),
  // with a grid_mapping variable "crs" holding its WKT (empty: a grid_mapping without one).
  bool projected = false;
  std::string crs_wkt = {};
  // An ensemble in one file: a leading `realization` dimension, member k's current (and the
  // level's) being realization_scales[k] times the fixture's (empty: no such dimension).
  std::vector<double> realization_scales = {};
};

inline void write_cf(const std::string& path, const ModelFixture& f, const CfOptions& o = {}) {
  const ModelGridSpec& s = f.grid;
  const ModelGeometry g = model_geometry(f.grid);
  const Projection p(s.crs);
  const std::size_t Y = s.rows, X = s.cols, T = f.times_s.size(), n = X * Y;
  const std::size_t K = o.depths_m.empty() ? 1 : o.depths_m.size();
  const std::vector<double> scales = o.realization_scales.empty() ? std::vector<double>{1.0} : o.realization_scales;
  const std::size_t R = scales.size();
  std::vector<double> U(R * T * K * n, std::nan("")), V(R * T * K * n, std::nan("")), level(R * T * n, std::nan(""));
  std::vector<double> angle(n), depth(n);
  for (std::size_t q = 0; q < n; ++q) {
    angle[q] = g.alfa_rad[q] * 180 / M_PI;
    depth[q] = f.land(int(q / X), int(q % X)) ? std::nan("") : f.depth(int(q / X), int(q % X));
  }
  for (std::size_t m = 0; m < R; ++m)
  for (std::size_t t = 0; t < T; ++t) {
    const double ts = f.times_s[t] * f.seconds_per_unit;
    for (std::size_t q = 0; q < n; ++q) {
      const int r = int(q / X), c = int(q % X);
      if (f.land(r, c) || f.dry(ts, r, c)) continue;
      level[(m * T + t) * n + q] = scales[m] * f.level(ts);
      const PlaneVector cur = f.current(ts, g.x[q], g.y[q]);
      for (std::size_t k = 0; k < K; ++k) {
        const double factor = scales[m] * (o.depths_m.empty() ? 1.0 : 1.0 / (1.0 + o.depths_m[k] / 10));
        const PlaneVector scaled{factor * cur.x, factor * cur.y};
        const std::size_t i = ((m * T + t) * K + k) * n + q;
        if (o.grid_relative) {
          U[i] = along(p, g.x[q], g.y[q], scaled, g.alfa_rad[q]);
          V[i] = along(p, g.x[q], g.y[q], scaled, g.alfa_rad[q] + M_PI / 2);
        } else {
          const PlaneVector en = plane_to_east_north(p, g.x[q], g.y[q], scaled);
          U[i] = en.x, V[i] = en.y;
        }
      }
    }
  }
  NcFile nc = NcFile::create(path);
  nc.put_att("", "Conventions", "CF-1.8");
  nc.put_att("", "comment", f.comment);
  if (!o.realization_scales.empty()) {
    nc.define_dim("realization", R);
    nc.define_var("realization", NC_INT, {"realization"});
    nc.put_att("realization", "standard_name", "realization");
  }
  nc.define_dim("time", T);
  if (K > 1) nc.define_dim("depth", K);
  nc.define_dim("y", Y);
  nc.define_dim("x", X);
  nc.define_var("time", NC_DOUBLE, {"time"});
  nc.put_att("time", "units", f.time_units);
  nc.put_att("time", "calendar", f.calendar);
  nc.put_att("time", "standard_name", "time");
  if (K > 1) {
    nc.define_var("depth", NC_DOUBLE, {"depth"});
    nc.put_att("depth", "positive", "down");
    nc.put_att("depth", "units", "m");
  }
  if (o.projected) {
    nc.define_var("x", NC_DOUBLE, {"x"});
    nc.put_att("x", "standard_name", "projection_x_coordinate");
    nc.put_att("x", "units", "m");
    nc.define_var("y", NC_DOUBLE, {"y"});
    nc.put_att("y", "standard_name", "projection_y_coordinate");
    nc.put_att("y", "units", "m");
    nc.define_var("crs", NC_INT, {});
    if (!o.crs_wkt.empty()) nc.put_att("crs", "crs_wkt", o.crs_wkt);
  } else {
    nc.define_var("nav_lon", NC_DOUBLE, {"y", "x"});
    nc.put_att("nav_lon", "standard_name", "longitude");
    nc.put_att("nav_lon", "units", "degrees_east");
    nc.define_var("nav_lat", NC_DOUBLE, {"y", "x"});
    nc.put_att("nav_lat", "standard_name", "latitude");
    nc.put_att("nav_lat", "units", "degrees_north");
  }
  std::vector<std::string> dims = K > 1 ? std::vector<std::string>{"time", "depth", "y", "x"}
                                        : std::vector<std::string>{"time", "y", "x"};
  std::vector<std::string> level_dims{"time", "y", "x"};
  if (!o.realization_scales.empty()) dims.insert(dims.begin(), "realization"), level_dims.insert(level_dims.begin(), "realization");
  define_current(nc, "uo", dims, f.pack_currents);
  define_current(nc, "vo", dims, f.pack_currents);
  nc.put_att("uo", "standard_name", o.grid_relative ? "sea_water_x_velocity" : "eastward_sea_water_velocity");
  nc.put_att("vo", "standard_name", o.grid_relative ? "sea_water_y_velocity" : "northward_sea_water_velocity");
  for (const char* var : {"uo", "vo"}) {
    if (o.projected) nc.put_att(var, "grid_mapping", "crs");
    else nc.put_att(var, "coordinates", "nav_lon nav_lat");
  }
  if (o.grid_relative) {
    nc.define_var("grid_angle", NC_DOUBLE, {"y", "x"});
    nc.put_att("grid_angle", "long_name", "angle from true east to the grid x axis");
    nc.put_att("grid_angle", "units", "degrees");
  }
  nc.define_var("zos", NC_FLOAT, level_dims);
  nc.put_att("zos", "standard_name", "sea_surface_height");
  nc.define_var("deptho", NC_FLOAT, {"y", "x"});
  nc.put_att("deptho", "standard_name", "sea_floor_depth_below_geoid");
  nc.end_definitions();
  nc.write("time", f.times_s.data());
  if (!o.realization_scales.empty()) {
    std::vector<int> members(R);
    for (std::size_t m = 0; m < R; ++m) members[m] = static_cast<int>(m);
    nc.write("realization", members.data());
  }
  if (K > 1) nc.write("depth", o.depths_m.data());
  if (o.projected) {
    std::vector<double> xs(X), ys(Y);
    for (std::size_t i = 0; i < X; ++i) xs[i] = g.x[i];
    for (std::size_t j = 0; j < Y; ++j) ys[j] = g.y[j * X];
    nc.write("x", xs.data());
    nc.write("y", ys.data());
  } else {
    nc.write("nav_lon", g.lon.data());
    nc.write("nav_lat", g.lat.data());
  }
  put_short_packed(nc, "uo", U, f.pack_currents);
  put_short_packed(nc, "vo", V, f.pack_currents);
  if (o.grid_relative) nc.write("grid_angle", angle.data());
  std::vector<float> lf(level.begin(), level.end()), df(depth.begin(), depth.end());
  for (auto& x : lf)
    if (std::isnan(x)) x = NC_FILL_FLOAT;
  for (auto& x : df)
    if (std::isnan(x)) x = NC_FILL_FLOAT;
  nc.write("zos", lf.data());
  nc.write("deptho", df.data());
  nc.close();
}

// A scenario reading `forecast` (a file of fixture `f`, in `layout`), with its target on the
// model's middle cell and its area a lon/lat box of half-widths `half_lon`, `half_lat` around it.
inline ScenarioText scenario_around_middle(const ModelFixture& f, const std::string& forecast, const std::string& layout,
                                           const std::string& work_dir, double half_lon = 0.005,
                                           double half_lat = 0.004) {
  const ModelGeometry g = model_geometry(f.grid);
  const std::size_t mid = std::size_t(f.grid.rows / 2) * f.grid.cols + f.grid.cols / 2;
  ScenarioText st;
  st.forecast = forecast;
  st.layout = layout;
  st.work_dir = work_dir;
  st.lon_min = g.lon[mid] - half_lon, st.lon_max = g.lon[mid] + half_lon;
  st.lat_min = g.lat[mid] - half_lat, st.lat_max = g.lat[mid] + half_lat;
  st.target_lon = g.lon[mid], st.target_lat = g.lat[mid];
  return st;
}

// Which of the model's wet centres a comparison of ingested currents takes.
enum class Centres {
  wet,                  // every wet one
  off_the_edge,         // off the model's outer ring, where centre values are one-sided
  with_wet_neighbours,  // whose four neighbours are wet too: a face mean is exact for a linear
                        // current only when both faces are open
};

// The largest difference between the east/north currents ingest delivered at the model's
// centres and the fixture's current times `scale`, over the centres `which` takes.
inline double centre_current_error(const ModelFixture& f, const ModelForecast& m, double scale = 1,
                                   Centres which = Centres::wet) {
  const ModelGeometry g = model_geometry(f.grid);
  const Projection p(f.grid.crs);
  const int rows = m.grid.rows, cols = m.grid.cols;
  double worst = 0;
  for (std::size_t k = 0; k < m.times.size(); ++k) {
    const std::uint8_t* wet = &m.state.wet[k * m.grid.size()];
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < cols; ++c) {
        const std::size_t q = m.grid.index(r, c), i = k * m.grid.size() + q;
        if (!wet[q]) continue;
        const bool edge = r == 0 || c == 0 || r == rows - 1 || c == cols - 1;
        if (which != Centres::wet && edge) continue;
        if (which == Centres::with_wet_neighbours && !(wet[q - 1] && wet[q + 1] && wet[q - cols] && wet[q + cols]))
          continue;
        const PlaneVector en = plane_to_east_north(p, g.x[q], g.y[q], f.current(m.times[k] - kFixtureEpoch, g.x[q], g.y[q]));
        worst = std::max({worst, std::fabs(m.state.east_mps[i] - scale * en.x),
                          std::fabs(m.state.north_mps[i] - scale * en.y)});
      }
  }
  return worst;
}

}  // namespace tideplan::test
