// The exported GeoTIFFs read back with GDAL: Cloud-Optimized layout, compression, overviews,
// the scenario's CRS, north-up geotransform, NaN nodata on land and unreachable cells, band
// descriptions and units, provenance, and the values of value.nc and maps.nc.
#include <catch2/catch.hpp>

#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "core/solver/value_solver.hpp"
#include "io/file_checksum.hpp"
#include "io/artefacts/maps_artefact.hpp"
#include "io/artefacts/value_artefact.hpp"
#include "tests/support/exported_scenario.hpp"
#include "tests/support/gdal_datasets.hpp"

namespace fs = std::filesystem;
using namespace tideplan;
using namespace tideplan::test;

namespace {

// A band as tideplan's [y][x] south-to-north order.
std::vector<float> read_band(GDALDataset& d, int b) {
  const int nx = d.GetRasterXSize(), ny = d.GetRasterYSize();
  std::vector<float> file(std::size_t(nx) * ny), out(file.size());
  REQUIRE(d.GetRasterBand(b)->RasterIO(GF_Read, 0, 0, nx, ny, file.data(), nx, ny, GDT_Float32, 0, 0) == CE_None);
  for (int line = 0; line < ny; ++line)
    for (int i = 0; i < nx; ++i) out[std::size_t(ny - 1 - line) * nx + i] = file[std::size_t(line) * nx + i];
  return out;
}

std::string shell_sha256(const fs::path& p) {
  FILE* pipe = popen(("sha256sum '" + p.string() + "'").c_str(), "r");
  char buf[65] = {};
  REQUIRE(std::fread(buf, 1, 64, pipe) == 64);
  pclose(pipe);
  return std::string(buf, 64);
}

// What every exported map must satisfy.
void check_common(GDALDataset& d, const TinyScenario& s, const std::string& units) {
  CHECK(std::string(d.GetDriver()->GetDescription()) == "GTiff");
  const char* layout = d.GetMetadataItem("LAYOUT", "IMAGE_STRUCTURE");
  REQUIRE(layout);
  CHECK(std::string(layout) == "COG");
  CHECK(std::string(d.GetMetadataItem("COMPRESSION", "IMAGE_STRUCTURE")) == "DEFLATE");
  CHECK(std::string(d.GetMetadataItem("PREDICTOR", "IMAGE_STRUCTURE")) == "3");  // floating point
  CHECK(d.GetRasterXSize() == s.grid.nx);
  CHECK(d.GetRasterYSize() == s.grid.ny);
  double gt[6];
  REQUIRE(d.GetGeoTransform(gt) == CE_None);
  CHECK(gt[0] == Approx(s.grid.x0_m - 50.0));
  CHECK(gt[1] == Approx(100.0));
  CHECK(gt[2] == 0.0);
  CHECK(gt[3] == Approx(s.grid.y_max_m() + 50.0));  // north-up: the top edge
  CHECK(gt[4] == 0.0);
  CHECK(gt[5] == Approx(-100.0));
  OGRSpatialReference expected;
  expected.importFromEPSG(32629);
  REQUIRE(d.GetSpatialRef());
  CHECK(d.GetSpatialRef()->IsSame(&expected));
  CHECK(std::string(d.GetMetadataItem("TIDEPLAN_SCENARIO")) == "tiny");
  CHECK(std::string(d.GetMetadataItem("VEHICLE_SPEED_MPS")) == "1.000");
  CHECK(std::string(d.GetMetadataItem("WINDOW_START")) == "2018-09-13T00:00Z");
  CHECK(std::string(d.GetMetadataItem("TIDEPLAN_GIT_COMMIT")).size() >= 7);
  // No forecast file behind this scenario: the flow artefact stands in, with its checksum.
  CHECK(std::string(d.GetMetadataItem("FORECAST_FILE")) == "flow.nc");  // relative to the product folder
  CHECK(std::string(d.GetMetadataItem("FORECAST_SHA256")) == shell_sha256(s.work / "flow.nc"));
  for (int b = 1; b <= d.GetRasterCount(); ++b) {
    int has = 0;
    const double nodata = d.GetRasterBand(b)->GetNoDataValue(&has);
    CHECK(has);
    CHECK(std::isnan(nodata));
    CHECK(d.GetRasterBand(b)->GetOverviewCount() >= 1);
    CHECK(std::string(d.GetRasterBand(b)->GetDescription()).size() > 0);
  }
  CHECK(std::string(d.GetRasterBand(1)->GetUnitType()) == units);
}

// Equal where both are numbers, NaN at the same cells.
void check_same(const std::vector<float>& got, const std::vector<float>& want, double tol) {
  REQUIRE(got.size() == want.size());
  std::size_t both = 0;
  for (std::size_t p = 0; p < got.size(); ++p) {
    INFO("cell " << p);
    REQUIRE(std::isnan(got[p]) == std::isnan(want[p]));
    if (!std::isnan(want[p])) {
      REQUIRE(got[p] == Approx(want[p]).margin(tol));
      ++both;
    }
  }
  CHECK(both > 0);
}

std::vector<float> hours(const std::vector<double>& t, double origin) {
  std::vector<float> h(t.size());
  for (std::size_t p = 0; p < t.size(); ++p) h[p] = std::isnan(t[p]) ? NAN : float((t[p] - origin) / 3600.0);
  return h;
}

}  // namespace

TEST_CASE("sha256 of bytes and files agrees with FIPS 180-4 and sha256sum") {
  CHECK(sha256_hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  CHECK(sha256_hex("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  const std::string long_text(1000003, 'q');  // several blocks, an odd tail
  const fs::path p = temp_dir("checksum") / "q.txt";
  write_text(p, long_text);
  CHECK(sha256_file_hex(p) == shell_sha256(p));
}

TEST_CASE("value.tif has one COG band per departure time with the values of value.nc") {
  const TinyScenario& s = exported_tiny_scenario();
  const ValueArtefact values = read_values(s.work / "value.nc");
  const ValueFunction& v = values.by_speed.front();
  Dataset d = open_raster(s.work / "value.tif");
  check_common(*d, s, "s");
  REQUIRE(d->GetRasterCount() == int(v.departures.size()));
  for (std::size_t k = 0; k < v.departures.size(); ++k) {
    CHECK(std::string(d->GetRasterBand(int(k) + 1)->GetDescription()) == format_iso8601(v.departures[k]));
    std::vector<float> want(v.layer(k), v.layer(k) + v.grid.size());
    for (float& x : want) x = v.reachable(x) ? x : NAN;
    check_same(read_band(*d, int(k) + 1), want, 0);
  }
  // Land is nodata; an open-water cell east of the target holds the exact least time of a
  // uniform current (case 1), within the solver's accuracy.
  const std::vector<float> first = read_band(*d, 1);
  CHECK(std::isnan(first[s.grid.index(2, s.grid.ny - 2)]));
  const int i = 40, j = 16;
  const double exact = arrival_time_uniform(s.target_x_m - s.grid.x(i), s.target_y_m - s.grid.y(j), s.u_mps, s.v_mps,
                                            1.0, s.target_radius_m);
  CHECK(first[s.grid.index(i, j)] == Approx(exact).epsilon(0.03));
  CHECK(fs::exists(s.work / "value.qml"));
  CHECK(read_text(s.work / "value.qml").find("singlebandpseudocolor") != std::string::npos);
}

TEST_CASE("every other vehicle has value_<name>.tif with the value function of its own speed") {
  const TinyScenario& s = exported_tiny_scenario();
  const ValueArtefact values = read_values(s.work / "value.nc");
  REQUIRE(values.by_speed.size() == 2);  // 1.0 m/s (the main vehicle and auv-2) and 0.8 m/s (auv-3)
  for (const auto& [name, speed] : {std::pair<const char*, double>{"auv-2", 1.0}, {"auv-3", 0.8}}) {
    INFO(name);
    const ValueFunction* v = values.for_speed(speed);
    REQUIRE(v);
    Dataset d = open_raster(s.work / (std::string("value_") + name + ".tif"));
    check_common(*d, s, "s");
    CHECK(std::stod(d->GetMetadataItem("SPEED_MPS")) == Approx(speed));
    REQUIRE(d->GetRasterCount() == int(v->departures.size()));
    for (std::size_t k = 0; k < v->departures.size(); k += 5) {
      std::vector<float> want(v->layer(k), v->layer(k) + v->grid.size());
      for (float& x : want) x = v->reachable(x) ? x : NAN;
      check_same(read_band(*d, int(k) + 1), want, 0);
    }
    CHECK(fs::exists(s.work / (std::string("value_") + name + ".qml")));
  }
  // The slower vehicle needs longer from the same open-water cell.
  const int i = 40, j = 16;
  CHECK(values.for_speed(0.8)->layer(0)[s.grid.index(i, j)] > 1.1 * values.for_speed(1.0)->layer(0)[s.grid.index(i, j)]);
}

TEST_CASE("the deployment maps are COGs with the values of maps.nc") {
  const TinyScenario& s = exported_tiny_scenario();
  const MapsArtefact m = read_maps(s.work / "maps.nc");
  const double origin = s.start;
  auto values = [&](const char* name) {
    REQUIRE(m.layer(name));
    return m.layer(name)->values;
  };
  auto floats = [&](const char* name) {
    const std::vector<double> v = values(name);
    return std::vector<float>(v.begin(), v.end());
  };
  struct Case {
    const char* file;
    std::vector<float> want;
    const char* units;
    double tol;
  };
  const std::vector<Case> cases = {
      {"deploy_time.tif", hours(values("deploy_time"), origin), "h", 1e-6},
      {"time_to_target.tif", floats("time_to_target"), "s", 0},
      {"arrival_time.tif", hours(values("arrival_time"), origin), "h", 1e-6},
      {"velocity_gain.tif", floats("velocity_gain"), "1", 0}};
  for (const Case& c : cases) {
    INFO(c.file);
    Dataset d = open_raster(s.work / c.file);
    check_common(*d, s, c.units);
    check_same(read_band(*d, 1), c.want, c.tol);
    CHECK(fs::exists(s.work / fs::path(c.file).replace_extension(".qml")));
  }
  Dataset t = open_raster(s.work / "deploy_time.tif");
  CHECK(std::string(t->GetMetadataItem("TIME_ORIGIN")) == "2018-09-13T00:00Z");
}

TEST_CASE("each rendezvous pair has a band and a t_r COG matching maps.nc") {
  const TinyScenario& s = exported_tiny_scenario();
  const MapsArtefact m = read_maps(s.work / "maps.nc");
  REQUIRE(m.rendezvous.size() == 2);
  for (const RendezvousPair& r : m.rendezvous) {
    INFO(r.follower);
    REQUIRE(r.leader_reachable);
    Dataset band = open_raster(s.work / ("meet_" + r.follower + "_band.tif"));
    check_common(*band, s, "1");
    REQUIRE(band->GetRasterCount() == 2);
    std::vector<float> in_band(m.grid.size());
    std::size_t ones = 0;
    for (std::size_t p = 0; p < in_band.size(); ++p) {
      in_band[p] = std::isnan(r.maps.same_departure_mismatch_s[p]) ? NAN : float(r.maps.band[p]);
      ones += r.maps.band[p];
    }
    CHECK(ones > 0);
    check_same(read_band(*band, 1), in_band, 0);
    check_same(read_band(*band, 2), r.maps.same_departure_mismatch_s, 0);
    CHECK(std::string(band->GetRasterBand(2)->GetUnitType()) == "s");
    Dataset tr = open_raster(s.work / ("meet_" + r.follower + "_tr.tif"));
    check_common(*tr, s, "h");
    check_same(read_band(*tr, 1), hours(r.maps.free_departure, s.start), 1e-6);
    check_same(read_band(*tr, 2), r.maps.free_residual_s, 0);
  }
}
