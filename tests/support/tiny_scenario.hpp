#pragma once
// A tiny synthetic scenario for the export and unattended-run tests: a uniform current on a
// 100 m grid in UTM zone 29N with a block of land in the north-west corner, written as
// flow.nc into the scenario's work folder, and the scenario YAML that solves and exports it.
#include <filesystem>
#include <string>

#include "core/clock.hpp"
#include "io/artefacts/flow_artefact.hpp"
#include "io/geo/projection.hpp"
#include "tests/support/fixtures.hpp"

namespace tideplan::test {

struct TinyScenario {
  std::filesystem::path folder, yaml, work;
  PlaneGrid grid{48, 32, 480000.0, 4250000.0, 100.0, 100.0};
  double u_mps = 0.3, v_mps = -0.1;
  double target_x_m = 482400.0, target_y_m = 4251600.0, target_radius_m = 150.0;
  UtcSeconds start = 1536796800.0;  // 2018-09-13T00:00Z
  // Land: the block west of land_x_m and north of land_y_m.
  double land_x_m = 481000.0, land_y_m = 4252400.0;
  bool land(int i, int j) const { return grid.x(i) < land_x_m && grid.y(j) >= land_y_m; }
};

inline void write_tiny_flow(const TinyScenario& s, const std::filesystem::path& path, double hours = 4) {
  std::vector<double> times;
  for (double t = 0; t <= hours * 3600.0 + 1; t += 1800.0) times.push_back(s.start + t);
  FlowField f = uniform_flow(s.grid.nx, s.grid.ny, s.grid.dx_m, times,
                             [&](double) { return std::pair<double, double>{s.u_mps, s.v_mps}; });
  f.grid = s.grid;
  for (std::size_t k = 0; k < times.size(); ++k)
    for (int j = 0; j < s.grid.ny; ++j)
      for (int i = 0; i < s.grid.nx; ++i)
        if (s.land(i, j)) f.obstacle[f.at(k, i, j)] = 1;
  f.crs_wkt = Projection("EPSG:32629").wkt();
  write_flow(path, f, {"test", "tiny", "synthetic uniform current"});
}

// `extra` is appended to the YAML (e.g. rendezvous or export keys).
// `refine` divides the grid spacing, for tests that need a solve lasting a few seconds.
inline TinyScenario make_tiny_scenario(const std::string& test_name, const std::string& extra = "",
                                       const std::string& window = "1h", int refine = 1) {
  TinyScenario s;
  s.grid.nx = (s.grid.nx - 1) * refine + 1;
  s.grid.ny = (s.grid.ny - 1) * refine + 1;
  s.grid.dx_m /= refine;
  s.grid.dy_m /= refine;
  s.folder = temp_dir(test_name);
  s.work = s.folder / "out" / "tiny";
  s.yaml = s.folder / "tiny.yaml";
  write_tiny_flow(s, s.work / "flow.nc");
  write_text(s.yaml, "name: tiny\nwork_dir: " + s.work.string() +
                         "\narea:\n  crs: EPSG:32629\nvehicle:\n  name: auv-1\n  speed_mps: 1.0\n"
                         "target:\n  x_m: " + std::to_string(s.target_x_m) + "\n  y_m: " +
                         std::to_string(s.target_y_m) + "\n  radius_m: " + std::to_string(s.target_radius_m) +
                         "\nwindow:\n  start: first_forecast_time\n  duration: " + window +
                         "\n  departure_step: 20min\n  arrival_margin: 2h\n" + extra);
  return s;
}

}  // namespace tideplan::test
