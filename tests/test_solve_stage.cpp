// tideplan-solve end to end: flow.nc in, value.nc out, and every kind of bad input refused
// with exit status 2, a clear message and no artefact.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <netcdf.h>

#include "core/solver/target_approach.hpp"
#include "core/solver/value_solver.hpp"
#include "io/artefacts/flow_artefact.hpp"
#include "io/netcdf_file.hpp"
#include "io/artefacts/value_artefact.hpp"
#include "io/scenario/derive_request.hpp"
#include "io/scenario/scenario.hpp"
#include "tests/support/exact_solutions.hpp"
#include "tests/support/fixtures.hpp"

using namespace tideplan;
using namespace tideplan::test;
namespace fs = std::filesystem;

namespace {

const double kStart = 1536881220.0;  // 2018-09-13T23:27Z

FlowField small_flow() {
  std::vector<double> times;
  for (int k = 0; k <= 12; ++k) times.push_back(kStart + k * 600.0);
  FlowField f = uniform_flow(41, 31, 100, times, [](double) { return std::pair{0.3, 0.1}; });
  f.grid.x0_m = 500000;
  f.grid.y0_m = 4250000;
  // An island west of the target, present at every time.
  for (std::size_t k = 0; k < times.size(); ++k)
    for (int j = 12; j <= 18; ++j)
      for (int i = 10; i <= 12; ++i) f.obstacle[f.at(k, i, j)] = 1;
  return f;
}

struct Case {
  fs::path dir, scenario;
};

Case make_case(const std::string& name, const std::string& extra_yaml, bool write_flow_file = true) {
  Case c;
  c.dir = temp_dir("solve-" + name);
  c.scenario = c.dir / "s.yaml";
  write_text(c.scenario, "work_dir: " + c.dir.string() +
                             "\ntarget: {x_m: 503000, y_m: 4251500, radius_m: 100}\n"
                             "window: {start: 2018-09-13T23:27Z, duration: 1h, departure_step: 10min, arrival_margin: 1h}\n" +
                             extra_yaml);
  if (write_flow_file) write_flow(c.dir / "flow.nc", small_flow(), {"test", "s", ""});
  return c;
}

void expect_refused(const Case& c, const std::string& message) {
  const StageRun r = run_stage_exe("tideplan-solve", "--scenario " + c.scenario.string());
  INFO(r.output);
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains(message));
  CHECK_FALSE(fs::exists(c.dir / "value.nc"));
}

}  // namespace

TEST_CASE("tideplan-solve writes value.nc that matches the in-process solver") {
  const Case c = make_case("ok", "");
  const StageRun r = run_stage_exe("tideplan-solve", "--scenario " + c.scenario.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.output, Catch::Contains("INFO  solve:"));
  const ValueArtefact a = read_values(c.dir / "value.nc");
  REQUIRE(a.by_speed.size() == 1);
  const ValueFunction& V = a.by_speed[0];
  CHECK(V.departures.size() == 7);
  CHECK(V.departures.front() == kStart);
  CHECK(a.target.x_m == 503000);
  const ValueFunction direct = solve_value_function(small_flow(), a.target, 1.0,
                                                    DepartureWindow::from_duration(kStart, 3600, 600, 3600), SolverSettings{});
  CHECK(V.seconds == direct.seconds);
  // En route: two within each departure step, then the margin's hour every 200 s before the horizon.
  REQUIRE(V.en_route_times.size() == 6 * 2 + 17);
  CHECK(V.en_route_times == direct.en_route_times);
  CHECK(V.en_route_times.front() == kStart + 200);
  CHECK(V.en_route_times[12] == kStart + 3800);
  CHECK(V.en_route_seconds == direct.en_route_seconds);
  // The island's shore points, at every kept layer.
  REQUIRE(!V.shore_edges.empty());
  CHECK(V.shore_edges == direct.shore_edges);
  CHECK(V.shore_seconds == direct.shore_seconds);
  CHECK(V.shore_seconds.size() == (7 + 29) * V.shore_edges.size());
  CHECK(std::count_if(V.shore_seconds.begin(), V.shore_seconds.end(), [&](float s) { return V.reachable(s); }) > 0);
  // Away from the island, the uniform-current formula holds.
  CHECK(V.at(0, 35, 5) == Approx(exact_uniform_steady(503500, 4250500, 503000, 4251500, 100, 1.0, 0.3, 0.1)).epsilon(0.02));
  CHECK(V.at(0, 11, 15) == Approx(V.unreachable_s));  // on the island
  const NcFile nc = NcFile::open(c.dir / "value.nc");
  CHECK(nc.text_att("", "Conventions").value() == "CF-1.8");
  CHECK(nc.text_att("value_function", "units").value() == "s");
}

// The paths' final approach must fly the approaches the solve's V assumes next to the disc
// (planners/derive_products.cpp): value.nc carries their reach and step, and derive's request
// takes them from it, not from the defaults.
TEST_CASE("value.nc records the flown approaches, and derive's request takes them from it") {
  const Case c = make_case("approach", "solver: {approach_reach_m: 350}\n");
  const StageRun r = run_stage_exe("tideplan-solve", "--scenario " + c.scenario.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  const ValueArtefact a = read_values(c.dir / "value.nc");
  CHECK(a.settings.approach_reach_m == 350);
  CHECK(a.settings.approach_step_cells == SolverSettings{}.approach_step_cells);
  // derive is run from a scenario that no longer says so (the defaults' 600 m): value.nc wins.
  write_text(c.scenario, "work_dir: " + c.dir.string() +
                             "\ntarget: {x_m: 503000, y_m: 4251500, radius_m: 100}\n"
                             "window: {start: 2018-09-13T23:27Z, duration: 1h, departure_step: 10min, arrival_margin: 1h}\n");
  const Scenario s = load_scenario(c.scenario);
  REQUIRE(s.solver.approach_reach_m == SolverSettings{}.approach_reach_m);
  CHECK(derive_request(s, a).solved_with.approach_reach_m == 350);
  const ApproachOptions o = flown_approach_options(derive_request(s, a).solved_with);
  CHECK(o.reach_m == 350);
  CHECK(o.step_cells == SolverSettings{}.approach_step_cells);
}

// Every setting that shapes V comes back from value.nc as the solve had it, not as a default: a
// reader needing one (derive needs the approaches') must not get the wrong one silently.
TEST_CASE("value.nc carries every solver setting, and read_values returns them all") {
  const Case c = make_case("settings", "solver: {max_step_length_m: 400, internal_step: 2min, unreachable_value: 3d, "
                                       "approach_reach_m: 450, target_refinement: 3}\n");
  const StageRun r = run_stage_exe("tideplan-solve", "--scenario " + c.scenario.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  ValueArtefact a = read_values(c.dir / "value.nc");
  CHECK(a.settings.max_step_length_m == 400);
  CHECK(a.settings.internal_step_s == 120);
  CHECK(a.settings.unreachable_s == 3 * 86400);
  CHECK(a.settings.approach_reach_m == 450);
  CHECK(a.settings.target_refinement == 3);
  CHECK(a.settings.terminal == TerminalCondition::unreachable);

  // Those no scenario key sets, written and read back directly.
  SolverSettings s;
  s.terminal = TerminalCondition::hold_last;
  s.internal_step_s = 90, s.max_step_length_m = 250, s.max_step_cells = 4, s.approach_reach_m = 300;
  s.approach_every_s = 300, s.approach_step_cells = 0.25, s.target_refinement = 4, s.unreachable_s = 5e5;
  s.steady_tolerance_s = 1e-4, s.steady_max_sweeps = 77;
  a.settings = s;
  write_values(c.dir / "again.nc", a, {"test", "settings", ""});
  const SolverSettings b = read_values(c.dir / "again.nc").settings;
  CHECK(b.terminal == s.terminal);
  CHECK(b.internal_step_s == s.internal_step_s);
  CHECK(b.max_step_length_m == s.max_step_length_m);
  CHECK(b.max_step_cells == s.max_step_cells);
  CHECK(b.approach_reach_m == s.approach_reach_m);
  CHECK(b.approach_every_s == s.approach_every_s);
  CHECK(b.approach_step_cells == s.approach_step_cells);
  CHECK(b.target_refinement == s.target_refinement);
  CHECK(b.unreachable_s == s.unreachable_s);
  CHECK(b.steady_tolerance_s == s.steady_tolerance_s);
  CHECK(b.steady_max_sweeps == s.steady_max_sweeps);

  // A hand-edited file: a terminal that is neither, a refinement that is no count.
  auto edit = [&](const char* att, const std::string& text, double number) {
    int nc = 0;
    REQUIRE(nc_open((c.dir / "again.nc").c_str(), NC_WRITE, &nc) == NC_NOERR);
    REQUIRE(nc_redef(nc) == NC_NOERR);
    if (!text.empty()) REQUIRE(nc_put_att_text(nc, NC_GLOBAL, att, text.size(), text.c_str()) == NC_NOERR);
    else REQUIRE(nc_put_att_double(nc, NC_GLOBAL, att, NC_DOUBLE, 1, &number) == NC_NOERR);
    REQUIRE(nc_close(nc) == NC_NOERR);
  };
  edit("solver_terminal", "hold_first", 0);
  REQUIRE_THROWS_WITH(read_values(c.dir / "again.nc"),
                      Catch::Contains("again.nc") && Catch::Contains("'solver_terminal' must be 'unreachable' or 'hold_last'"));
  edit("solver_terminal", "unreachable", 0);
  edit("solver_target_refinement", "", 2.5);
  REQUIRE_THROWS_WITH(read_values(c.dir / "again.nc"), Catch::Contains("'solver_target_refinement' must be a whole number"));
}

TEST_CASE("an internal step shorter than the automatic one is warned of, naming the file and both steps") {
  // The island makes the automatic step 300 s here (500 m at 1.32 m/s, dividing 10 min).
  const Case short_step = make_case("short-step", "solver: {internal_step: 60s}\n");
  const StageRun r = run_stage_exe("tideplan-solve", "--scenario " + short_step.scenario.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.output, Catch::Contains(short_step.scenario.string() + ": solver.internal_step 60 s is shorter than "
                                                                       "the automatic 300 s at 1.00 m/s"));
  for (const std::string step : {"300s", "auto"}) {
    const Case ok = make_case("step-" + step, "solver: {internal_step: " + step + "}\n");
    const StageRun q = run_stage_exe("tideplan-solve", "--scenario " + ok.scenario.string());
    INFO(q.output);
    REQUIRE(q.status == 0);
    CHECK_THAT(q.output, !Catch::Contains("shorter than the automatic"));
  }
}

TEST_CASE("--help and --version exit 0, unknown flags exit 2") {
  CHECK(run_stage_exe("tideplan-solve", "--help").status == 0);
  const StageRun v = run_stage_exe("tideplan-solve", "--version");
  CHECK(v.status == 0);
  CHECK_THAT(v.output, Catch::Contains("tideplan-solve 0."));
  CHECK(run_stage_exe("tideplan-solve", "--scenari x.yaml").status == 2);
  CHECK(run_stage_exe("tideplan-solve", "").status == 2);
}

TEST_CASE("bad configuration is refused with exit status 2") {
  expect_refused(make_case("unknown-key", "vehicle: {sped_mps: 1}\n"), "unknown key 'vehicle.sped_mps'");
  expect_refused(make_case("wrong-type", "vehicle: {speed_mps: quick}\n"), "'vehicle.speed_mps': expected a number");
  expect_refused(make_case("zero-speed", "vehicle: {speed_mps: 0}\n"), "expected a positive number");
  expect_refused(make_case("too-big", "solver: {max_memory_gib: 0.00001}\n"), "solver.max_memory_gib");
}

TEST_CASE("bad targets are refused") {
  Case c = make_case("target-outside", "");
  write_text(c.scenario, read_text(c.scenario) + "\n");
  {
    const Case o = make_case("target-out", "");
    write_text(o.scenario, "work_dir: " + o.dir.string() +
                               "\ntarget: {x_m: 900000, y_m: 4251500}\nwindow: {start: 2018-09-13T23:27Z, duration: 1h}\n");
    expect_refused(o, "lies outside the grid");
  }
  {
    const Case o = make_case("target-on-land", "");
    write_text(o.scenario, "work_dir: " + o.dir.string() +
                               "\ntarget: {x_m: 501100, y_m: 4251500}\nwindow: {start: 2018-09-13T23:27Z, duration: 1h}\n");
    expect_refused(o, "lies on an obstacle");
  }
}

TEST_CASE("bad flow.nc is refused") {
  expect_refused(make_case("missing-flow", "", false), "flow.nc: file not found");
  {
    const Case c = make_case("malformed-flow", "", false);
    write_text(c.dir / "flow.nc", "this is not NetCDF\n");
    expect_refused(c, "not a readable NetCDF file");
  }
  {
    const Case c = make_case("missing-variable", "", false);
    NcFile nc = NcFile::create(c.dir / "flow.nc");
    nc.define_dim("time", 1);
    nc.define_dim("y", 2);
    nc.define_dim("x", 2);
    nc.define_var("u", NC_FLOAT, {"time", "y", "x"});
    nc.close();
    expect_refused(c, "missing variable 'v'");
  }
  {
    const Case c = make_case("nan-current", "", false);
    FlowField f = small_flow();
    f.u_mps[f.at(3, 30, 20)] = std::nanf("");
    write_flow(c.dir / "flow.nc", f, {"test", "s", ""});
    expect_refused(c, "variable 'u' is not a finite current");
  }
  {
    const Case c = make_case("window-outside", "window: {start: 2018-09-15T00:00Z}\n");
    expect_refused(c, "outside the forecast, which covers 2018-09-13T23:27Z to 2018-09-14T01:27Z");
  }
}

TEST_CASE("a failed run leaves the last good value.nc untouched") {
  const Case c = make_case("keep-last", "");
  REQUIRE(run_stage_exe("tideplan-solve", "--scenario " + c.scenario.string()).status == 0);
  const auto before = fs::last_write_time(c.dir / "value.nc");
  const auto size = fs::file_size(c.dir / "value.nc");
  write_text(c.dir / "flow.nc", "corrupt\n");
  CHECK(run_stage_exe("tideplan-solve", "--scenario " + c.scenario.string()).status == 2);
  CHECK(fs::last_write_time(c.dir / "value.nc") == before);
  CHECK(fs::file_size(c.dir / "value.nc") == size);
  for (const auto& e : fs::directory_iterator(c.dir)) CHECK(e.path().filename().string().rfind(".tmp-", 0) != 0);
}
