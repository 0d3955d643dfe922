// Refusal before allocation (solver.max_memory_gib): tideplan-regrid and
// tideplan-synth-forecast refuse a grid too large for memory with exit 2 and one line naming
// the key, before they allocate its buffers. Each stage runs with its address space capped at
// 3 GiB, so that a stage that allocated first would fail with bad_alloc (exit 1) rather than
// take the machine's memory, and under /usr/bin/time for its peak memory.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>

#include "core/errors.hpp"
#include "io/scenario/operational_area.hpp"
#include "tests/support/hostile_paths.hpp"
#include "tests/support/model_fixtures.hpp"
#include "tests/support/scenario_text.hpp"

namespace fs = std::filesystem;
using namespace tideplan;
using namespace tideplan::test;

namespace {

struct CappedRun {
  int status = -1;
  std::string output;
  double peak_mib = 0;
};

CappedRun run_capped(const fs::path& dir, const std::string& stage, const fs::path& yaml) {
  const fs::path time_file = dir / (stage + ".time");
  const ProgramRun r =
      run_in(dir, {"/usr/bin/time", "-f", "%M", "-o", time_file.string(), "/usr/bin/prlimit", "--as=3221225472", "--",
                   std::string(TIDEPLAN_BIN_DIR) + "/" + stage, "--scenario", yaml.string()});
  CappedRun c{r.status, r.output, 0};
  const std::string t = read_text(time_file);
  const auto last = t.find_last_of("0123456789");
  if (last != std::string::npos) c.peak_mib = std::stod(t.substr(t.find_last_of('\n', last) + 1)) / 1024.0;
  return c;
}

std::size_t lines(const std::string& s) { return std::count(s.begin(), s.end(), '\n'); }

}  // namespace

TEST_CASE("regrid refuses a grid too large for memory before allocating it") {
  const fs::path dir = temp_dir("hostile-regrid-memory");
  ModelFixture f;
  f.times_s = every_10min(3);
  write_delft3d((dir / "map.nc").string(), f);
  ScenarioText st = scenario_around_middle(f, (dir / "map.nc").string(), "delft3d", (dir / "out").string());
  st.lon_min = st.lon_max = st.lat_min = st.lat_max = 0;  // the whole model: 3 km x 2.4 km
  for (const auto& [resolution, memory] : {std::pair<double, std::string>{1, "0.25"}, {0.01, "auto"}}) {
    INFO("resolution_m " << resolution << ", max_memory_gib " << memory);
    st.resolution_m = resolution;
    st.extra = "solver:\n  max_memory_gib: " + memory + "\n";
    write_text(dir / "s.yaml", st.yaml());
    const ProgramRun ingest = run_in(dir, {std::string(TIDEPLAN_BIN_DIR) + "/tideplan-ingest", "--scenario",
                                           (dir / "s.yaml").string()});
    INFO(ingest.output);
    REQUIRE(ingest.status == 0);
    const CappedRun r = run_capped(dir, "tideplan-regrid", dir / "s.yaml");
    INFO(r.output);
    CHECK(r.status == 2);
    CHECK_THAT(r.output, Catch::Contains("s.yaml: key 'area.resolution_m': a grid of") &&
                             Catch::Contains("allowed (solver.max_memory_gib); use a coarser area.resolution_m"));
    CHECK(lines(r.output) == 1);
    CHECK(r.peak_mib < 200);
    CHECK_FALSE(fs::exists(dir / "out" / "flow.nc"));
  }
}

TEST_CASE("synth-forecast refuses a resolution too fine for memory before building its grid") {
  const fs::path dir = temp_dir("hostile-synth-memory");
  const std::string land_mask = std::string(TIDEPLAN_SOURCE_DIR) + "/scenarios/sado/land_mask_1arcsec.tif";
  for (const auto& [resolution, memory] : {std::pair<std::string, std::string>{"5", "1"}, {"0.01", "auto"}}) {
    INFO("resolution_m " << resolution << ", max_memory_gib " << memory);
    write_text(dir / "syn.yaml", "work_dir: " + (dir / "out").string() +
                                     "\nforecast:\n  layout: delft3d\n  synthetic:\n    enabled: true\n"
                                     "    start: \"2018-09-13T20:00Z\"\n    duration: 1h\n    resolution_m: " +
                                     resolution + "\n    land_mask: " + land_mask +
                                     "\ntarget: {lon: -8.80, lat: 38.47}\nsolver:\n  max_memory_gib: " + memory + "\n");
    const CappedRun r = run_capped(dir, "tideplan-synth-forecast", dir / "syn.yaml");
    INFO(r.output);
    CHECK(r.status == 2);
    CHECK_THAT(r.output, Catch::Contains("syn.yaml: key 'forecast.synthetic.resolution_m': a synthetic model grid of") &&
                             Catch::Contains("use a coarser forecast.synthetic.resolution_m"));
    CHECK(lines(r.output) == 1);
    CHECK(r.peak_mib < 200);
    CHECK_FALSE(fs::exists(dir / "out" / "synthetic" / "sado-map.nc"));
  }
}

TEST_CASE("a grid with more nodes along a side than an int holds is refused, not wrapped") {
  AreaSpec area;
  area.crs = "EPSG:32629";
  area.lon_min = -9.0, area.lon_max = -8.7, area.lat_min = 38.40, area.lat_max = 38.55;
  const double model_extent[4] = {0, 0, 0, 0};
  area.resolution_m = 1e-5;  // some 2.6e9 nodes along x: an int cast wrapped to a small grid
  const OperationalGridSize size = operational_grid_size(area, model_extent);
  CHECK(size.nx > 2e9);
  CHECK_THROWS_WITH(make_operational_area(area, model_extent),
                    Catch::Contains("key 'area.resolution_m': a grid of") && Catch::Contains("more than 1073741824"));
  area.resolution_m = 100;
  const OperationalArea ok = make_operational_area(area, model_extent);
  CHECK(ok.grid.nx == operational_grid_size(area, model_extent).nx);
  CHECK(ok.grid.nx > 250);
  CHECK(ok.grid.nx < 280);
}
