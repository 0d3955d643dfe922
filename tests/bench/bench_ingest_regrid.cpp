// Times ingest + regrid of a 300 x 200-cell Delft3D-FLOW model with 145 time steps (a day
// every 10 min) onto a 100 m grid: reading the model file, writing forecast.nc, reading it
// back, regridding, writing flow.nc. Prints one JSON line. Target: at most 3 s on 2 cores.
#include <omp.h>
#include <time.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "io/artefacts/flow_artefact.hpp"
#include "io/stages/ingest_stage.hpp"
#include "io/stages/regrid_stage.hpp"
#include "io/log.hpp"
#include "io/scenario/scenario.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/model_fixtures.hpp"
#include "tests/support/scenario_text.hpp"

using namespace tideplan;
using namespace tideplan::test;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// CPU time of the process (all threads): on a machine shared with other jobs, wall time
// says more about the neighbours than about this code.
double cpu_seconds() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

// A uniform tidal current along the grid, an island of land and a drying bank, written
// directly (the test fixture writer projects every face, too slow for this size).
void write_model(const std::string& path, const ModelGridSpec& spec, std::size_t times) {
  const ModelGeometry g = model_geometry(spec);
  const std::size_t N = spec.rows, M = spec.cols, n = N * M;
  std::vector<int> kcs(n, 1);
  std::vector<float> alfas(n), dps(n, 12);
  for (std::size_t p = 0; p < n; ++p) {
    const std::size_t r = p / M, c = p % M;
    if (r > 80 && r < 120 && c > 130 && c < 170) kcs[p] = 0;  // an island
    if (r > 20 && r < 40) dps[p] = 1.5;                          // a bank that dries at low water
    alfas[p] = static_cast<float>(g.alfa_rad[p] * 180 / M_PI);
  }
  NcFile nc = NcFile::create(path);
  nc.put_att("", "comment", "benchmark model");
  nc.define_dim("time", times);
  nc.define_dim("N", N);
  nc.define_dim("M", M);
  nc.define_dim("KMAXOUT_RESTR", 1);
  nc.define_var("time", NC_DOUBLE, {"time"});
  nc.put_att("time", "units", "seconds since 2018-09-10 00:00:00");
  for (const char* v : {"XZ", "YZ"}) nc.define_var(v, NC_DOUBLE, {"N", "M"});
  nc.define_var("ALFAS", NC_FLOAT, {"N", "M"});
  nc.define_var("KCS", NC_INT, {"N", "M"});
  nc.define_var("DPS0", NC_FLOAT, {"N", "M"});
  for (const char* v : {"U1", "V1"}) nc.define_var(v, NC_FLOAT, {"time", "KMAXOUT_RESTR", "N", "M"});
  for (const char* v : {"KFU", "KFV"}) nc.define_var(v, NC_INT, {"time", "N", "M"});
  nc.define_var("S1", NC_FLOAT, {"time", "N", "M"});
  nc.end_definitions();
  std::vector<double> t(times);
  for (std::size_t k = 0; k < times; ++k) t[k] = 600.0 * k;
  nc.write("time", t.data());
  nc.write("XZ", g.lon.data());
  nc.write("YZ", g.lat.data());
  nc.write("ALFAS", alfas.data());
  nc.write("KCS", kcs.data());
  nc.write("DPS0", dps.data());
  std::vector<float> u(n), v(n), s1(n);
  std::vector<int> kfu(n), kfv(n);
  for (std::size_t k = 0; k < times; ++k) {
    const double w = 2 * M_PI * t[k] / 44712, level = 1.2 * std::cos(w);
    for (std::size_t p = 0; p < n; ++p) {
      const std::size_t r = p / M, c = p % M;
      const bool wet = kcs[p] && dps[p] + level > 0.1;
      const bool east_wet = c + 1 < M && kcs[p + 1] && dps[p + 1] + level > 0.1;
      const bool north_wet = r + 1 < N && kcs[p + M] && dps[p + M] + level > 0.1;
      kfu[p] = wet && east_wet;
      kfv[p] = wet && north_wet;
      u[p] = kfu[p] ? static_cast<float>(0.9 * std::sin(w)) : 0.0f;
      v[p] = kfv[p] ? static_cast<float>(0.3 * std::cos(w)) : 0.0f;
      s1[p] = static_cast<float>(level);
    }
    nc.write_slab("U1", {k, 0, 0, 0}, {1, 1, N, M}, u.data());
    nc.write_slab("V1", {k, 0, 0, 0}, {1, 1, N, M}, v.data());
    nc.write_slab("S1", {k, 0, 0}, {1, N, M}, s1.data());
    nc.check(nc_put_vara_int(nc.id(), nc.var("KFU"), std::vector<std::size_t>{k, 0, 0}.data(),
                             std::vector<std::size_t>{1, N, M}.data(), kfu.data()), "KFU");
    nc.check(nc_put_vara_int(nc.id(), nc.var("KFV"), std::vector<std::size_t>{k, 0, 0}.data(),
                             std::vector<std::size_t>{1, N, M}.data(), kfv.data()), "KFV");
  }
  nc.close();
}

}  // namespace

int main() {
  Log::set_level(LogLevel::warn);
  const auto dir = temp_dir("bench-ingest-regrid");
  ModelGridSpec spec;
  spec.rows = 200, spec.cols = 300, spec.spacing_m = 100, spec.rotation_deg = 10;
  const std::size_t times = 145;
  write_model((dir / "map.nc").string(), spec, times);
  const ModelGeometry g = model_geometry(spec);
  double lon0 = 1e9, lon1 = -1e9, lat0 = 1e9, lat1 = -1e9;
  for (std::size_t p = 0; p < g.lon.size(); ++p)
    lon0 = std::min(lon0, g.lon[p]), lon1 = std::max(lon1, g.lon[p]), lat0 = std::min(lat0, g.lat[p]),
    lat1 = std::max(lat1, g.lat[p]);
  ScenarioText st;
  st.forecast = (dir / "map.nc").string();
  st.work_dir = (dir / "out").string();
  st.lon_min = lon0, st.lon_max = lon1, st.lat_min = lat0, st.lat_max = lat1;
  const std::size_t mid = std::size_t(spec.rows / 2 + 40) * spec.cols + spec.cols / 2;
  st.target_lon = g.lon[mid], st.target_lat = g.lat[mid];
  st.window_start = "first_forecast_time";
  st.duration = "24h";
  st.extra = "vehicle:\n  min_depth_m: 1.0\n";
  write_text(dir / "s.yaml", st.yaml());
  const Scenario s = load_scenario(dir / "s.yaml");

  const double cpu0 = cpu_seconds();
  const auto t0 = std::chrono::steady_clock::now();
  const ForecastArtefact a = ingest_forecast(s);
  const double ingest_s = seconds_since(t0);
  auto t1 = std::chrono::steady_clock::now();
  write_forecast(s.artefact("forecast.nc"), a, {"bench", "bench", ""});
  const double write_forecast_s = seconds_since(t1);
  t1 = std::chrono::steady_clock::now();
  const ForecastArtefact back = read_forecast(s.artefact("forecast.nc"));
  const double read_forecast_s = seconds_since(t1);
  t1 = std::chrono::steady_clock::now();
  const FlowField flow = regrid_forecast(s, back.forecast);
  const double regrid_s = seconds_since(t1);
  t1 = std::chrono::steady_clock::now();
  write_flow(s.artefact("flow.nc"), flow, {"bench", "bench", ""});
  const double write_flow_s = seconds_since(t1);
  const double total_s = seconds_since(t0), cpu_s = cpu_seconds() - cpu0;
  std::printf("{\"bench\":\"ingest-regrid\",\"model_cells\":\"%d x %d\",\"times\":%zu,\"grid\":\"%d x %d at %.0f m\","
              "\"ingest_s\":%.3f,\"write_forecast_s\":%.3f,\"read_forecast_s\":%.3f,\"regrid_s\":%.3f,"
              "\"write_flow_s\":%.3f,\"total_s\":%.3f,\"cpu_s\":%.3f,\"threads\":%d,\"target_s\":3}\n",
              spec.cols, spec.rows, a.forecast.times.size(), flow.grid.nx, flow.grid.ny, flow.grid.dx_m, ingest_s,
              write_forecast_s, read_forecast_s, regrid_s, write_flow_s, total_s, cpu_s, omp_get_max_threads());
  std::filesystem::remove_all(dir);  // 290 MB of files nobody needs to look at
  return 0;
}
