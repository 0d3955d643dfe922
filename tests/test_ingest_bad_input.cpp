// Bad model files and scenarios through the stage executables: one line naming the file, the
// variable or key and what was expected, exit status 2, and no artefact written.
#include <catch2/catch.hpp>

#include <netcdf.h>

#include <filesystem>

#include "tests/support/fixtures.hpp"
#include "tests/support/model_fixtures.hpp"
#include "tests/support/scenario_text.hpp"

using namespace tideplan;
using namespace tideplan::test;
namespace fs = std::filesystem;

namespace {

struct Case {
  fs::path dir, model, scenario;
  ScenarioText text;
};

Case make_case(const std::string& name, const ModelFixture& f) {
  Case c;
  c.dir = temp_dir(name);
  c.model = c.dir / "map.nc";
  ModelFixture fx = f;
  if (fx.times_s.empty())
    for (double s = 0; s <= 4 * 3600; s += 600) fx.times_s.push_back(s);
  write_delft3d(c.model.string(), fx);
  c.text = scenario_around_middle(fx, c.model.string(), "delft3d", (c.dir / "out").string());
  c.scenario = c.dir / "s.yaml";
  write_text(c.scenario, c.text.yaml());
  return c;
}

Case make_case(const std::string& name) {
  const ModelFixture f;
  return make_case(name, f);
}

// Edits the model file in place with netCDF-C.
template <class Fn>
void edit(const fs::path& file, Fn fn) {
  int id;
  REQUIRE(nc_open(file.c_str(), NC_WRITE, &id) == NC_NOERR);
  fn(id);
  REQUIRE(nc_close(id) == NC_NOERR);
}

int varid(int id, const char* name) {
  int v;
  REQUIRE(nc_inq_varid(id, name, &v) == NC_NOERR);
  return v;
}

void require_refused(const Case& c, const std::string& stage, const std::vector<std::string>& words,
                     const std::string& artefact) {
  const StageRun r = run_stage_exe(stage, "--scenario " + c.scenario.string());
  INFO(r.output);
  REQUIRE(r.status == 2);
  const auto error_line = r.output.substr(r.output.find("ERROR"));
  REQUIRE(error_line.find('\n') == error_line.size() - 1);  // one line
  for (const auto& w : words) REQUIRE(error_line.find(w) != std::string::npos);
  REQUIRE_FALSE(fs::exists(c.dir / "out" / artefact));
  for (const auto& e : fs::directory_iterator(c.dir / "out", fs::directory_options::skip_permission_denied))
    REQUIRE(e.path().filename().string().rfind(".tmp-", 0) != 0);
}

void require_ingest_refused(const Case& c, const std::vector<std::string>& words) {
  fs::create_directories(c.dir / "out");
  require_refused(c, "tideplan-ingest", words, "forecast.nc");
}

}  // namespace

TEST_CASE("a good Delft3D file ingests and regrids (the cases below differ from it in one thing)") {
  const Case c = make_case("bad-none");
  REQUIRE(run_stage_exe("tideplan-ingest", "--scenario " + c.scenario.string()).status == 0);
  REQUIRE(run_stage_exe("tideplan-regrid", "--scenario " + c.scenario.string()).status == 0);
  REQUIRE(fs::exists(c.dir / "out" / "flow.nc"));
}

TEST_CASE("missing variable") {
  const Case c = make_case("bad-missing");
  edit(c.model, [](int id) {
    REQUIRE(nc_redef(id) == NC_NOERR);
    REQUIRE(nc_rename_var(id, varid(id, "S1"), "WATERLEVEL") == NC_NOERR);
  });
  require_ingest_refused(c, {c.model.string(), "missing variable 'S1'"});
}

TEST_CASE("mismatched dimensions") {
  const Case c = make_case("bad-dims");
  edit(c.model, [](int id) {
    REQUIRE(nc_redef(id) == NC_NOERR);
    int n, m, v;
    REQUIRE(nc_inq_dimid(id, "N", &n) == NC_NOERR);
    REQUIRE(nc_inq_dimid(id, "M", &m) == NC_NOERR);
    REQUIRE(nc_rename_var(id, varid(id, "ALFAS"), "ALFAS_OLD") == NC_NOERR);
    const int dims[2] = {m, n};  // transposed
    REQUIRE(nc_def_var(id, "ALFAS", NC_FLOAT, 2, dims, &v) == NC_NOERR);
  });
  require_ingest_refused(c, {c.model.string(), "'ALFAS' has shape (30, 24), expected (N, M) = (24, 30)"});
}

TEST_CASE("NaN inside a wet cell") {
  const Case c = make_case("bad-nan");
  edit(c.model, [](int id) {
    const std::size_t at[4] = {8, 0, 10, 10};  // 01:20, within the window
    const float nan = std::nanf("");
    REQUIRE(nc_put_var1_float(id, varid(id, "U1"), at, &nan) == NC_NOERR);
  });
  require_ingest_refused(c, {c.model.string(), "'U1'", "wet u-point", "n 10, m 10"});
}

TEST_CASE("fill value inside a wet cell") {
  const Case c = make_case("bad-fill");
  edit(c.model, [](int id) {
    const std::size_t at[3] = {9, 5, 7};
    const float fill = NC_FILL_FLOAT;
    REQUIRE(nc_put_var1_float(id, varid(id, "S1"), at, &fill) == NC_NOERR);
  });
  require_ingest_refused(c, {c.model.string(), "'S1'", "wet cell", "n 5, m 7"});
}

TEST_CASE("times that go back or repeat") {
  const Case back = make_case("bad-back");
  edit(back.model, [](int id) {
    const std::size_t at = 5;
    const double t = 1000;
    REQUIRE(nc_put_var1_double(id, varid(id, "time"), &at, &t) == NC_NOERR);
  });
  require_ingest_refused(back, {back.model.string(), "'time' goes back in time at index 5"});
  const Case twice = make_case("bad-twice");
  edit(twice.model, [](int id) {
    const std::size_t at = 5;
    const double t = 2400;
    REQUIRE(nc_put_var1_double(id, varid(id, "time"), &at, &t) == NC_NOERR);
  });
  require_ingest_refused(twice, {twice.model.string(), "'time' repeats the time 2018-09-10T00:40Z"});
}

TEST_CASE("unsupported calendar") {
  ModelFixture f;
  f.calendar = "noleap";
  const Case c = make_case("bad-calendar", f);
  require_ingest_refused(c, {c.model.string(), "calendar 'noleap' is not supported"});
}

TEST_CASE("window not covered by the forecast says which span is covered") {
  Case c = make_case("bad-window");
  c.text.window_start = "2018-09-10T03:00Z";
  write_text(c.scenario, c.text.yaml());
  require_ingest_refused(c, {c.model.string(), "covers 2018-09-10T00:00Z to 2018-09-10T04:00Z",
                             "2018-09-10T03:00Z to 2018-09-10T05:00Z", "window.start"});
}

TEST_CASE("operational area outside the model domain") {
  Case c = make_case("bad-area");
  REQUIRE(run_stage_exe("tideplan-ingest", "--scenario " + c.scenario.string()).status == 0);
  c.text.lon_min += 0.5, c.text.lon_max += 0.5, c.text.target_lon += 0.5;
  write_text(c.scenario, c.text.yaml());
  require_refused(c, "tideplan-regrid", {"key 'area'", "outside the model domain"}, "flow.nc");
}

TEST_CASE("target on land") {
  ModelFixture f;
  f.land = [](int r, int c) { return r >= 10 && r < 14 && c >= 13 && c < 17; };
  const Case c = make_case("bad-target", f);
  REQUIRE(run_stage_exe("tideplan-ingest", "--scenario " + c.scenario.string()).status == 0);
  require_refused(c, "tideplan-regrid", {c.scenario.string(), "key 'target'", "land"}, "flow.nc");
}

TEST_CASE("a forecast span or a grid too big for memory is refused before it is read or allocated") {
  // 13 times of 24 x 30 cells hold 122 kB; 0.00001 GiB is 10.7 kB.
  Case c = make_case("bad-memory-ingest");
  c.text.extra = "solver: {max_memory_gib: 0.00001}\n";
  write_text(c.scenario, c.text.yaml());
  require_ingest_refused(c, {c.model.string(), "13 forecast times of 24 x 30 model cells", "solver.max_memory_gib",
                             "window.duration"});
  // The forecast fits in 1 MiB, the flow field at 5 m over the area (3.8 MB) does not.
  Case d = make_case("bad-memory-regrid");
  d.text.extra = "solver: {max_memory_gib: 0.001}\n";
  d.text.resolution_m = 5;
  write_text(d.scenario, d.text.yaml());
  REQUIRE(run_stage_exe("tideplan-ingest", "--scenario " + d.scenario.string()).status == 0);
  require_refused(d, "tideplan-regrid", {d.scenario.string(), "key 'area.resolution_m'", "at 5 m", "solver.max_memory_gib"}, "flow.nc");
}
