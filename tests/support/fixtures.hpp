#pragma once
// Shared helpers for tests: temporary folders, scenario files written from text, running
// stage executables, and exact solutions of ../reference cases (docs/solver.md).
#include <cmath>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "core/flow/flow_field.hpp"

namespace tideplan::test {

// A fresh empty folder under the build tree (build/test-work/NAME-PID). It stays after the
// test process ends, for a look at a failure, and goes when a later run asks for NAME again.
std::filesystem::path temp_dir(const std::string& name);
void write_text(const std::filesystem::path& path, const std::string& text);
std::string read_text(const std::filesystem::path& path);

struct StageRun {
  int status = -1;
  std::string output;  // stderr and stdout
};
// scenarios/NAME.yaml as text with its data files (` sado/...`) named by absolute paths, for a
// copy of a shipped scenario written elsewhere.
inline std::string shipped_scenario_text(const std::string& name) {
  const std::string scenarios = std::string(TIDEPLAN_SOURCE_DIR) + "/scenarios/";
  std::string text = read_text(scenarios + name + ".yaml");
  for (std::size_t at = 0; (at = text.find(" sado/", at)) != std::string::npos; at += scenarios.size())
    text.replace(at, 6, " " + scenarios + "sado/");
  return text;
}

// Runs bin/<stage> with arguments; captures output.
StageRun run_stage_exe(const std::string& stage, const std::string& args);

// Times 0, step, 2 step, ... up to `end` (s).
inline std::vector<double> every(double step, double end) {
  std::vector<double> t;
  for (double s = 0; s <= end + 1e-9; s += step) t.push_back(s);
  return t;
}

// A flow field with the same current (u, v)(t) everywhere, on an n x n grid of spacing h
// from (0, 0), sampled at `times`.
template <class Fn>
FlowField uniform_flow(int nx, int ny, double h, const std::vector<double>& times, Fn current) {
  FlowField f;
  f.grid = {nx, ny, 0.0, 0.0, h, h};
  f.times = times;
  const std::size_t n = f.grid.size();
  f.u_mps.resize(n * times.size());
  f.v_mps.resize(n * times.size());
  f.obstacle.assign(n * times.size(), 0);
  for (std::size_t k = 0; k < times.size(); ++k) {
    const auto [u, v] = current(times[k]);
    for (std::size_t p = 0; p < n; ++p) {
      f.u_mps[k * n + p] = static_cast<float>(u);
      f.v_mps[k * n + p] = static_cast<float>(v);
    }
  }
  return f;
}

// Exact case 4's island: a disc of radius 1 km at (5 km, 5 km) by its true outline (the
// clearance is the distance to the circle) on a 101 x 101 grid of 100 m, in a steady current
// of u m/s east, over 8 h.
inline FlowField island_flow(double u) {
  FlowField f = uniform_flow(101, 101, 100.0, {0.0, 8 * 3600.0}, [u](double) { return std::pair<double, double>{u, 0.0}; });
  for (std::size_t k = 0; k < f.times.size(); ++k)
    for (int j = 0; j < f.grid.ny; ++j)
      for (int i = 0; i < f.grid.nx; ++i)
        f.clearance_m.push_back(static_cast<float>(std::hypot(f.grid.x(i) - 5000, f.grid.y(j) - 5000) - 1000));
  f.flags_from_clearance();
  return f;
}

// Exact case 2's tidal current (tests/support/exact_solutions.hpp) on an n x n grid of spacing h,
// sampled at `times`.
template <class Tide>
FlowField tidal_flow(const Tide& tide, int n, double h, const std::vector<double>& times) {
  return uniform_flow(n, n, h, times, [&](double t) {
    return std::pair{tide.w0 * std::sin(2 * M_PI * t / tide.period_s), tide.wy};
  });
}

}  // namespace tideplan::test
