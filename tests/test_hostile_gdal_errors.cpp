// GDAL/PROJ errors (issue 16, item 7): a forecast with an invalid latitude is refused with
// exit 2 and one line naming the file, the variable and the value's index, instead of
// hundreds of "ERROR 1: PROJ: utm: Invalid latitude" lines; a projection that fails says
// which point failed, once.
#include <catch2/catch.hpp>

#include <netcdf.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "io/geo/projection.hpp"
#include "tests/support/hostile_paths.hpp"
#include "tests/support/model_fixtures.hpp"
#include "tests/support/scenario_text.hpp"

namespace fs = std::filesystem;
using namespace tideplan;
using namespace tideplan::test;

namespace {

// Sets one value of a variable of an existing file, as a corrupted or hand-edited file has it.
void put_value(const fs::path& file, const std::string& var, std::size_t index, double value) {
  int nc = 0, id = 0;
  REQUIRE(nc_open(file.c_str(), NC_WRITE, &nc) == NC_NOERR);
  REQUIRE(nc_inq_varid(nc, var.c_str(), &id) == NC_NOERR);
  int ndims = 0;
  REQUIRE(nc_inq_varndims(nc, id, &ndims) == NC_NOERR);
  std::vector<int> dims(ndims);
  REQUIRE(nc_inq_vardimid(nc, id, dims.data()) == NC_NOERR);
  std::vector<std::size_t> at(ndims, 0);
  for (int d = ndims - 1; d >= 0; --d) {
    std::size_t len = 0;
    REQUIRE(nc_inq_dimlen(nc, dims[d], &len) == NC_NOERR);
    at[d] = index % len;
    index /= len;
  }
  REQUIRE(nc_put_var1_double(nc, id, at.data(), &value) == NC_NOERR);
  REQUIRE(nc_close(nc) == NC_NOERR);
}

std::size_t lines(const std::string& s) { return std::count(s.begin(), s.end(), '\n'); }

ProgramRun stage(const fs::path& dir, const std::string& name) {
  return run_in(dir, {std::string(TIDEPLAN_BIN_DIR) + "/tideplan-" + name, "--scenario", (dir / "s.yaml").string()});
}

}  // namespace

TEST_CASE("a model latitude beyond 90 degrees is one error naming file, variable and index") {
  const fs::path dir = temp_dir("gdal-bad-latitude");
  ModelFixture f;
  f.times_s = every_10min(4);
  write_delft3d((dir / "map.nc").string(), f);
  write_text(dir / "s.yaml", scenario_around_middle(f, (dir / "map.nc").string(), "delft3d", (dir / "out").string()).yaml());
  put_value(dir / "map.nc", "YZ", 37, 95.5);
  const ProgramRun r = stage(dir, "ingest");
  INFO(r.output);
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains("map.nc: variable 'YZ' at index 37 (of ") &&
                           Catch::Contains("gives latitude 95.5: expected -90 to 90 degrees"));
  CHECK(lines(r.output) == 1);
  CHECK_FALSE(fs::exists(dir / "out" / "forecast.nc"));
}

TEST_CASE("a forecast.nc with an invalid latitude is refused by regrid, without PROJ's error per point") {
  const fs::path dir = temp_dir("gdal-bad-latitude-artefact");
  ModelFixture f;
  f.times_s = every_10min(4);
  write_delft3d((dir / "map.nc").string(), f);
  ScenarioText st = scenario_around_middle(f, (dir / "map.nc").string(), "delft3d", (dir / "out").string());
  st.lon_min = st.lon_max = st.lat_min = st.lat_max = 0;  // the whole model: every position is projected
  write_text(dir / "s.yaml", st.yaml());
  REQUIRE(stage(dir, "ingest").status == 0);
  for (std::size_t k = 0; k < 200; ++k) put_value(dir / "out" / "forecast.nc", "lat", 3 * k, 91 + k);
  const ProgramRun r = stage(dir, "regrid");
  INFO(r.output);
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains("forecast.nc: variable 'lat' at index 0 (of ") &&
                           Catch::Contains("gives latitude 91"));
  CHECK_THAT(r.output, !Catch::Contains("PROJ"));
  CHECK(lines(r.output) == 1);
  CHECK_FALSE(fs::exists(dir / "out" / "flow.nc"));
}

TEST_CASE("a failed projection names the first point that failed") {
  const Projection utm("EPSG:32629");
  std::vector<double> lon{-8.9, -8.8, -8.7, -8.6}, lat{38.5, 38.5, 95.0, 97.0};
  try {
    utm.to_plane(lon, lat);
    FAIL("no error");
  } catch (const std::runtime_error& e) {
    CHECK_THAT(e.what(), Catch::Contains("projection of lon/lat failed at point 2 of 4 (-8.7, 95)"));
  }
  double x = 0, y = 0;
  CHECK_THROWS_WITH(utm.to_plane(-8.9, -91.0, x, y), Catch::Contains("at point 0 of 1 (-8.9, -91)"));
  utm.to_plane(-8.9, 38.5, x, y);
  CHECK(x == Approx(508710).margin(1000));
}
