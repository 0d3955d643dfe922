// tideplan.qgs opened as a GIS analyst would, in the QGIS of Debian 12 (python3-qgis, headless):
// scripts/report/render_qgis.py checks every layer valid in EPSG:32629, the styles of the
// project and of the GeoPackage applied, the temporal controller's range equal to the
// trajectories' span, times read as UTC with TZ=Europe/Lisbon and the synthetic-forecast note,
// and renders the two QGIS maps into figures/.
#include <catch2/catch.hpp>

#include <cstdlib>

#include "tests/support/exported_scenario.hpp"
#include "tests/support/gdal_datasets.hpp"

namespace fs = std::filesystem;
using namespace tideplan;
using namespace tideplan::test;

namespace {

// The tiny scenario marked as made from the synthetic forecast, as the sado scenarios are.
const TinyScenario& synthetic_tiny_scenario() {
  static const TinyScenario s = exported_scenario("export-qgis", kTinyRendezvous +
                                                                      "forecast:\n  synthetic:\n    enabled: true\n"
                                                                      "    land_mask: " TIDEPLAN_SOURCE_DIR
                                                                      "/scenarios/sado/land_mask_1arcsec.tif\n");
  return s;
}

}  // namespace

TEST_CASE("tideplan.qgs: QGIS headless loads every layer styled, in UTC, and renders the two maps") {
  const TinyScenario& s = synthetic_tiny_scenario();
  const std::string project = read_text(s.work / "tideplan.qgs");
  CHECK(project.find("SYNTHETIC") != std::string::npos);
  CHECK(project.find(s.folder.string()) == std::string::npos);  // paths relative to the project
  const std::string cmd = "TZ=Europe/Lisbon QT_QPA_PLATFORM=offscreen /usr/bin/python3 " TIDEPLAN_SOURCE_DIR
                          "/scripts/report/render_qgis.py " + s.work.string() + " --expect-crs EPSG:32629 2>&1";
  INFO(cmd);
  REQUIRE(std::system(cmd.c_str()) == 0);
  for (const char* png : {"qgis_time_to_target.png", "qgis_rendezvous.png"}) {
    Dataset d = open_raster(s.work / "figures" / png);
    CHECK(d->GetRasterXSize() == 1400);
  }
}

TEST_CASE("products of the synthetic forecast say so, and provenance names files relative to the product folder") {
  const TinyScenario& s = synthetic_tiny_scenario();
  for (const char* file : {"time_to_target.tif", "value.tif", "meet_auv-2_band.tif", "tideplan.gpkg"}) {
    INFO(file);
    Dataset d = open_vectors_or_raster(s.work / file);
    REQUIRE(d->GetMetadataItem("SYNTHETIC_FORECAST"));
    CHECK(std::string(d->GetMetadataItem("SYNTHETIC_FORECAST")) == "YES");
    // No forecast file exists for this scenario: the flow artefact stands in, named as the
    // runner publishes it (out/NAME/flow.nc), not as the staging folder it was made in.
    CHECK(std::string(d->GetMetadataItem("FORECAST_FILE")) == "flow.nc");
  }
  const std::string summary = read_text(s.work / "export.json");
  CHECK(summary.find("\"SYNTHETIC_FORECAST\": \"YES\"") != std::string::npos);
  // A scenario with a real forecast says NO.
  const TinyScenario& plain = exported_tiny_scenario();
  Dataset d = open_raster(plain.work / "time_to_target.tif");
  CHECK(std::string(d->GetMetadataItem("SYNTHETIC_FORECAST")) == "NO");
}

TEST_CASE("report.html of synthetic products: the banner, the QGIS maps, captions, no URL, no word broken in Chromium") {
  const TinyScenario& s = synthetic_tiny_scenario();
  const std::string work = s.work.string();
  for (const std::string& cmd : {"QT_QPA_PLATFORM=offscreen /usr/bin/python3 " TIDEPLAN_SOURCE_DIR
                                "/scripts/report/render_qgis.py " + work + " 2>&1",
                                "/usr/bin/python3 " TIDEPLAN_SOURCE_DIR "/scripts/report/make_report.py " + work,
                                "/usr/bin/python3 " TIDEPLAN_SOURCE_DIR "/tests/report/check_report.py " + work + " 2>&1"}) {
    INFO(cmd);
    REQUIRE(std::system(cmd.c_str()) == 0);
  }
  const std::string html = read_text(s.work / "report.html");
  CHECK(html.find("SYNTHETIC FORECAST") != std::string::npos);
  CHECK(html.find("alt='qgis_time_to_target.png'") != std::string::npos);
  CHECK(html.find("alt='qgis_rendezvous.png'") != std::string::npos);
  CHECK(html.find("tideplan.qgs as QGIS draws it") != std::string::npos);
  CHECK(html.find("://") == std::string::npos);
}
