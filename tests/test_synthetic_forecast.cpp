// Physical sanity of the synthetic Sado forecast (docs/synthetic-forecast.md), checked on the
// Delft3D map file the stage writes, with geometry recomputed here from the file's corner
// coordinates: no flow into land, mass conservation of the estuary, mouth speeds, drying
// flats, and the low water at Setubal.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <deque>
#include <map>

#include "core/clock.hpp"
#include "io/netcdf_file.hpp"
#include "io/geo/projection.hpp"
#include "tests/support/fixtures.hpp"

using namespace tideplan;
using Point = std::complex<double>;

namespace {

struct MapFile {
  int M = 0, N = 0, T = 0;
  std::vector<double> times;  // UTC seconds
  std::vector<double> alfas, dps0;
  std::vector<int> kcs;
  std::vector<Point> centre_geo, centre, corner;  // lon/lat, plane metres (EPSG:32629)
  std::vector<float> s1, u1, v1, kfu, kfv;         // [t][n][m]
  std::string source;
  std::size_t at(int m, int n) const { return std::size_t(n) * M + m; }
  std::size_t at(int t, int m, int n) const { return std::size_t(t) * M * N + at(m, n); }
  bool active(int m, int n) const { return m >= 0 && n >= 0 && m < M && n < N && kcs[at(m, n)] != 0; }
};

MapFile generate(const std::string& name, const std::string& start, const std::string& duration) {
  const auto dir = test::temp_dir(name);
  test::write_text(dir / "s.yaml", "forecast:\n  layout: delft3d\n  synthetic:\n    enabled: true\n    start: \"" + start +
                                       "\"\n    duration: " + duration + "\n    step: 10min\n    resolution_m: 100\n"
                                       "    land_mask: " TIDEPLAN_SOURCE_DIR "/scenarios/sado/land_mask_1arcsec.tif\n"
                                       "work_dir: " + dir.string() + "\ntarget:\n  lon: -8.8\n  lat: 38.457\n");
  const auto run = test::run_stage_exe("tideplan-synth-forecast", "--scenario " + (dir / "s.yaml").string());
  INFO(run.output);
  REQUIRE(run.status == 0);
  const NcFile nc = NcFile::open(dir / "synthetic" / "sado-map.nc");
  MapFile f;
  f.M = int(nc.dim_length("M"));
  f.N = int(nc.dim_length("N"));
  f.T = int(nc.dim_length("time"));
  REQUIRE(nc.dim_length("KMAXOUT_RESTR") == 1);
  REQUIRE(nc.text_att("time", "units").value() == "seconds since 2018-09-10 00:00:00");
  const double epoch = *parse_iso8601("2018-09-10T00:00Z");
  for (double s : nc.read_doubles("time")) f.times.push_back(epoch + s);
  f.source = nc.text_att("", "source").value_or("") + nc.text_att("", "comment").value_or("");
  f.alfas = nc.read_doubles("ALFAS");
  f.dps0 = nc.read_doubles("DPS0");
  for (double k : nc.read_doubles("KCS")) f.kcs.push_back(int(k));
  const auto xz = nc.read_doubles("XZ"), yz = nc.read_doubles("YZ");
  const auto xc = nc.read_doubles("XCOR"), yc = nc.read_doubles("YCOR");
  const Projection utm("EPSG:32629");
  for (std::size_t k = 0; k < xz.size(); ++k) {
    double x, y;
    f.centre_geo.push_back({xz[k], yz[k]});
    utm.to_plane(xz[k], yz[k], x, y);
    f.centre.push_back({x, y});
    utm.to_plane(xc[k], yc[k], x, y);
    f.corner.push_back({x, y});
  }
  f.s1 = nc.read_floats("S1");
  f.u1 = nc.read_floats("U1");
  f.v1 = nc.read_floats("V1");
  f.kfu = nc.read_floats("KFU");
  f.kfv = nc.read_floats("KFV");
  return f;
}

const MapFile& around_low_water() {
  static const MapFile f = generate("synth-low-water", "2018-09-13T20:00Z", "13h");
  return f;
}
const MapFile& at_springs() {
  static const MapFile f = generate("synth-springs", "2018-09-11T00:00Z", "13h");
  return f;
}

Point plane(double lon, double lat) {
  static const Projection utm("EPSG:32629");
  double x, y;
  utm.to_plane(lon, lat, x, y);
  return {x, y};
}

double cross(Point a, Point b) { return a.real() * b.imag() - a.imag() * b.real(); }
bool crosses(Point p, Point q, Point a, Point b) {
  return (cross(q - p, a - p) > 0) != (cross(q - p, b - p) > 0) && (cross(b - a, p - a) > 0) != (cross(b - a, q - a) > 0);
}

// The estuary: water reachable from Setubal without crossing the mouth, from the Outao cliff
// to the tip of Troia.
std::vector<char> estuary(const MapFile& f) {
  const Point a = plane(-8.938, 38.4932), b = plane(-8.906, 38.4916), setubal = plane(-8.89, 38.514);
  std::size_t seed = 0;
  double best = 1e300;
  for (int n = 0; n < f.N; ++n)
    for (int m = 0; m < f.M; ++m)
      if (f.active(m, n) && std::abs(f.centre[f.at(m, n)] - setubal) < best) best = std::abs(f.centre[f.at(m, n)] - setubal), seed = f.at(m, n);
  std::vector<char> in(f.kcs.size(), 0);
  std::deque<std::size_t> q{seed};
  in[seed] = 1;
  while (!q.empty()) {
    const int m = int(q.front() % f.M), n = int(q.front() / f.M);
    q.pop_front();
    for (auto [dm, dn] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
      if (!f.active(m + dm, n + dn) || in[f.at(m + dm, n + dn)]) continue;
      if (crosses(f.centre[f.at(m, n)], f.centre[f.at(m + dm, n + dn)], a, b)) continue;
      in[f.at(m + dm, n + dn)] = 1;
      q.push_back(f.at(m + dm, n + dn));
    }
  }
  return in;
}

// Corner (m+1/2, n+1/2) in metres; nullopt beyond the file's corner array.
bool has_corner(const MapFile& f, int m, int n) { return m >= 0 && n >= 0 && m < f.M && n < f.N; }
double u_length(const MapFile& f, int m, int n) { return std::abs(f.corner[f.at(m, n)] - f.corner[f.at(m, n - 1)]); }
double v_length(const MapFile& f, int m, int n) { return std::abs(f.corner[f.at(m, n)] - f.corner[f.at(m - 1, n)]); }
double area(const MapFile& f, int m, int n) {
  const Point p = f.corner[f.at(m, n)] - f.corner[f.at(m - 1, n - 1)], q = f.corner[f.at(m - 1, n)] - f.corner[f.at(m, n - 1)];
  return 0.5 * std::fabs(cross(p, q));
}
// Depth at a face: mean of the active sides' DPS0 + S1.
double face_depth(const MapFile& f, int t, int m, int n, int m2, int n2) {
  const double level = f.s1[f.at(t, m, n)];
  if (!f.active(m2, n2)) return f.dps0[f.at(m, n)] + level;
  if (!f.active(m, n)) return f.dps0[f.at(m2, n2)] + level;
  return 0.5 * (f.dps0[f.at(m, n)] + f.dps0[f.at(m2, n2)]) + level;
}

struct Balance {
  std::vector<double> inflow_m3s, volume_m3;
  std::size_t skipped_faces = 0;
};

Balance estuary_balance(const MapFile& f, const std::vector<char>& in) {
  Balance b;
  for (int t = 0; t < f.T; ++t) {
    double inflow = 0, volume = 0;
    for (int n = 0; n < f.N; ++n)
      for (int m = 0; m < f.M; ++m) {
        if (!in[f.at(m, n)]) continue;
        if (m < 1 || n < 1) {
          ++b.skipped_faces;
          continue;
        }
        volume += area(f, m, n) * std::max(0.0, f.dps0[f.at(m, n)] + f.s1[f.at(t, m, n)]);
        auto outside = [&](int m2, int n2) { return !f.active(m2, n2) || !in[f.at(m2, n2)]; };
        // Faces to the outside of the estuary region: +xi, -xi, +eta, -eta.
        if (outside(m + 1, n) && has_corner(f, m, n))
          inflow -= f.u1[f.at(t, m, n)] * face_depth(f, t, m, n, m + 1, n) * u_length(f, m, n);
        if (outside(m - 1, n))
          inflow += f.u1[f.at(t, m - 1, n)] * face_depth(f, t, m, n, m - 1, n) * u_length(f, m - 1, n);
        if (outside(m, n + 1) && has_corner(f, m, n))
          inflow -= f.v1[f.at(t, m, n)] * face_depth(f, t, m, n, m, n + 1) * v_length(f, m, n);
        if (outside(m, n - 1))
          inflow += f.v1[f.at(t, m, n - 1)] * face_depth(f, t, m, n, m, n - 1) * v_length(f, m, n - 1);
      }
    b.inflow_m3s.push_back(inflow);
    b.volume_m3.push_back(volume);
  }
  return b;
}

// Worst relative mismatch of net inflow against d(volume)/dt (central differences) over the
// times when the level moves at least half as fast as it ever does in the span.
double worst_mass_error(const MapFile& f, const Balance& b) {
  std::vector<double> dvdt(f.T, 0.0);
  double peak = 0;
  for (int t = 1; t + 1 < f.T; ++t) {
    dvdt[t] = (b.volume_m3[t + 1] - b.volume_m3[t - 1]) / (f.times[t + 1] - f.times[t - 1]);
    peak = std::max(peak, std::fabs(dvdt[t]));
  }
  double worst = 0;
  for (int t = 1; t + 1 < f.T; ++t)
    if (std::fabs(dvdt[t]) >= 0.5 * peak) worst = std::max(worst, std::fabs(b.inflow_m3s[t] - dvdt[t]) / std::fabs(dvdt[t]));
  return worst;
}

double centre_speed(const MapFile& f, int t, int m, int n) {
  auto mean = [](double a, bool wa, double b, bool wb) { return wa + wb ? ((wa ? a : 0) + (wb ? b : 0)) / (wa + wb) : 0.0; };
  const bool l = m > 0 && f.kfu[f.at(t, m - 1, n)] > 0, r = f.kfu[f.at(t, m, n)] > 0;
  const bool s = n > 0 && f.kfv[f.at(t, m, n - 1)] > 0, no = f.kfv[f.at(t, m, n)] > 0;
  const double u = mean(m > 0 ? f.u1[f.at(t, m - 1, n)] : 0, l, f.u1[f.at(t, m, n)], r);
  const double v = mean(n > 0 ? f.v1[f.at(t, m, n - 1)] : 0, s, f.v1[f.at(t, m, n)], no);
  return std::hypot(u, v);
}

}  // namespace

TEST_CASE("synthetic Sado forecast: the file says it is synthetic and ALFAS matches the grid") {
  const MapFile& f = around_low_water();
  REQUIRE(f.source.find("SYNTHETIC") != std::string::npos);
  REQUIRE(f.T == 79);
  // ALFAS against the direction of the centres' xi neighbours in local east/north metres.
  std::size_t checked = 0;
  double worst = 0;
  for (int n = 1; n + 1 < f.N; n += 7)
    for (int m = 1; m + 1 < f.M; m += 7) {
      const Point a = f.centre_geo[f.at(m - 1, n)], b = f.centre_geo[f.at(m + 1, n)];
      const double lat = 0.5 * (a.imag() + b.imag()) * M_PI / 180;
      const double east = (b.real() - a.real()) * std::cos(lat), north = b.imag() - a.imag();
      double d = std::atan2(north, east) * 180 / M_PI - f.alfas[f.at(m, n)];
      d = std::remainder(d, 360.0);
      worst = std::max(worst, std::fabs(d));
      ++checked;
    }
  REQUIRE(checked > 100);
  REQUIRE(worst < 0.5);
  // Genuinely curvilinear: the orientation and the spacing vary over the grid.
  const auto [lo, hi] = std::minmax_element(f.alfas.begin(), f.alfas.end());
  REQUIRE(*hi - *lo > 10);
  double shortest = 1e300, longest = 0;
  for (int n = 0; n < f.N; ++n)
    for (int m = 0; m + 1 < f.M; ++m) {
      const double d = std::abs(f.centre[f.at(m + 1, n)] - f.centre[f.at(m, n)]);
      shortest = std::min(shortest, d), longest = std::max(longest, d);
    }
  INFO("xi spacing " << shortest << " to " << longest << " m");
  REQUIRE(longest > 1.3 * shortest);
}

TEST_CASE("synthetic Sado forecast: low water at Setubal within 10 min of 2018-09-13T23:27Z") {
  const MapFile& f = around_low_water();
  const Point setubal = plane(-8.89, 38.514);
  int bm = -1, bn = -1;
  double best = 1e300;
  for (int n = 0; n < f.N; ++n)
    for (int m = 0; m < f.M; ++m)
      if (std::abs(f.centre[f.at(m, n)] - setubal) < best) best = std::abs(f.centre[f.at(m, n)] - setubal), bm = m, bn = n;
  REQUIRE(f.kcs[f.at(bm, bn)] == 1);  // the station is in water
  int k = 0;
  for (int t = 1; t < f.T; ++t)
    if (f.s1[f.at(t, bm, bn)] < f.s1[f.at(k, bm, bn)]) k = t;
  REQUIRE(k > 0);
  REQUIRE(k + 1 < f.T);
  const double a = f.s1[f.at(k - 1, bm, bn)], b = f.s1[f.at(k, bm, bn)], c = f.s1[f.at(k + 1, bm, bn)];
  const double low = f.times[k] + 0.5 * (a - c) / (a - 2 * b + c) * (f.times[k + 1] - f.times[k]);
  INFO("low water " << format_iso8601(low));
  REQUIRE(std::fabs(low - *parse_iso8601("2018-09-13T23:27Z")) <= 600);
  // About 3 m between this low water and the following high water (near springs).
  const auto [lo, hi] = std::minmax_element(f.s1.begin(), f.s1.end());
  REQUIRE(*hi - *lo > 2.4);
  REQUIRE(*hi - *lo < 3.4);
}

TEST_CASE("synthetic Sado forecast: no flow into land, none across dry faces") {
  const MapFile& f = around_low_water();
  std::size_t land_faces = 0, flowing = 0, dry_flowing = 0, wet_faces = 0;
  for (int t = 0; t < f.T; ++t)
    for (int n = 0; n < f.N; ++n)
      for (int m = 0; m < f.M; ++m) {
        const int k = f.kcs[f.at(m, n)];
        for (int d = 0; d < 2; ++d) {
          const int m2 = m + (d == 0), n2 = n + (d == 1);
          const int k2 = (m2 < f.M && n2 < f.N) ? f.kcs[f.at(m2, n2)] : 0;
          const float vel = (d == 0 ? f.u1 : f.v1)[f.at(t, m, n)];
          const float wet = (d == 0 ? f.kfu : f.kfv)[f.at(t, m, n)];
          // A face between an active water cell (KCS 1) and land or nothing.
          if ((k == 1 && k2 == 0) || (k == 0 && k2 == 1)) {
            ++land_faces;
            flowing += vel != 0.0f || wet != 0.0f;
          }
          if (k == 0 && k2 == 0 && (vel != 0.0f || wet != 0.0f)) ++flowing;
          if (wet == 0.0f && vel != 0.0f) ++dry_flowing;
          wet_faces += wet != 0.0f;
        }
      }
  REQUIRE(land_faces > 10000);
  REQUIRE(wet_faces > 100000);
  REQUIRE(flowing == 0);
  REQUIRE(dry_flowing == 0);
}

TEST_CASE("synthetic Sado forecast: the estuary's net inflow matches its change of volume") {
  for (const MapFile* f : {&around_low_water(), &at_springs()}) {
    const std::vector<char> in = estuary(*f);
    std::size_t cells = 0;
    for (int n = 0; n < f->N; ++n)
      for (int m = 0; m < f->M; ++m)
        if (in[f->at(m, n)]) {
          ++cells;
          // The region is closed by the mouth: its only open-boundary cells are the river's.
          if (f->kcs[f->at(m, n)] == 2) REQUIRE(f->centre_geo[f->at(m, n)].real() > -8.70);
        }
    REQUIRE(cells > 8000);
    const Balance b = estuary_balance(*f, in);
    REQUIRE(b.skipped_faces == 0);
    const double err = worst_mass_error(*f, b);
    const double prism = *std::max_element(b.volume_m3.begin(), b.volume_m3.end()) -
                         *std::min_element(b.volume_m3.begin(), b.volume_m3.end());
    double inflow_sum = 0;
    for (int t = 0; t + 1 < f->T; ++t)
      inflow_sum += 0.5 * (b.inflow_m3s[t] + b.inflow_m3s[t + 1]) * (f->times[t + 1] - f->times[t]);
    const double change = b.volume_m3.back() - b.volume_m3.front();
    INFO("worst relative mismatch " << err << ", prism " << prism / 1e6 << " Mm3, integrated inflow "
                                    << inflow_sum / 1e6 << " Mm3 vs change " << change / 1e6 << " Mm3");
    REQUIRE(prism > 1e8);
    REQUIRE(err < 0.05);
    REQUIRE(std::fabs(inflow_sum - change) < 0.02 * prism);
  }
}

TEST_CASE("synthetic Sado forecast: mouth speeds at springs, weak currents outside") {
  const MapFile& f = at_springs();
  const std::vector<char> in = estuary(f);
  const Point mouth = plane(-8.922, 38.4925);
  double peak_mouth = 0, peak_outside = 0;
  for (int t = 0; t < f.T; ++t)
    for (int n = 0; n < f.N; ++n)
      for (int m = 0; m < f.M; ++m) {
        if (!f.active(m, n)) continue;
        const double r = std::abs(f.centre[f.at(m, n)] - mouth), s = centre_speed(f, t, m, n);
        if (r < 800) peak_mouth = std::max(peak_mouth, s);
        if (!in[f.at(m, n)] && r > 6000) peak_outside = std::max(peak_outside, s);
      }
  INFO("peak mouth speed " << peak_mouth << " m/s, outside " << peak_outside << " m/s");
  REQUIRE(peak_mouth >= 1.5);
  REQUIRE(peak_mouth <= 2.0);
  REQUIRE(peak_outside < 0.5);
}

TEST_CASE("synthetic Sado forecast: intertidal flats dry at low water and flood at high water") {
  const MapFile& f = around_low_water();
  const std::vector<char> in = estuary(f);
  int low = 0, high = 0;
  for (int t = 0; t < f.T; ++t) {
    if (f.s1[f.at(t, 0, 0)] < f.s1[f.at(low, 0, 0)]) low = t;
    if (f.s1[f.at(t, 0, 0)] > f.s1[f.at(high, 0, 0)]) high = t;
  }
  auto wet = [&](int t, int m, int n) {
    return f.kfu[f.at(t, m, n)] > 0 || f.kfv[f.at(t, m, n)] > 0 || (m > 0 && f.kfu[f.at(t, m - 1, n)] > 0) ||
           (n > 0 && f.kfv[f.at(t, m, n - 1)] > 0);
  };
  std::size_t flats = 0, dry_at_low = 0, wet_at_high = 0;
  for (int n = 0; n < f.N; ++n)
    for (int m = 0; m < f.M; ++m) {
      const double bed = f.dps0[f.at(m, n)];
      // Bed between 1.0 m above and 1.0 m below mean sea level: intertidal at this range.
      if (!in[f.at(m, n)] || bed < -1.0 || bed > 1.0) continue;
      ++flats;
      dry_at_low += !wet(low, m, n);
      wet_at_high += wet(high, m, n);
    }
  INFO(flats << " flat cells; level " << f.s1[f.at(low, 0, 0)] << " m / " << f.s1[f.at(high, 0, 0)] << " m");
  REQUIRE(flats > 500);
  REQUIRE(dry_at_low >= 0.95 * flats);
  REQUIRE(wet_at_high >= 0.90 * flats);
}
