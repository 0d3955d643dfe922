// The figures and report.html of an exported scenario: every figure type is a PNG that GDAL
// opens, and the report embeds them and needs nothing from the network.
#include <catch2/catch.hpp>

#include <gdal_priv.h>

#include <cstdlib>
#include <sstream>
#include <unistd.h>

#include "io/artefacts/maps_artefact.hpp"
#include "tests/support/exported_scenario.hpp"

namespace fs = std::filesystem;
using namespace tideplan;
using namespace tideplan::test;

TEST_CASE("figures of every product type and a self-contained report.html") {
  const TinyScenario& s = exported_tiny_scenario(true);
  GDALAllRegister();
  const std::vector<std::string> figures = {
      "value_contours.png", "deploy_time.png",        "time_to_target.png",        "arrival_time.png",
      "velocity_gain.png",  "rendezvous_meet_auv-2.png", "tr_meet_auv-3.png", "rendezvous_trajectories.png"};
  for (const auto& f : figures) {
    INFO(f);
    GDALDataset* png = static_cast<GDALDataset*>(GDALOpen((s.work / "figures" / f).c_str(), GA_ReadOnly));
    REQUIRE(png);
    CHECK(std::string(png->GetDriver()->GetDescription()) == "PNG");
    CHECK(png->GetRasterXSize() >= 600);
    GDALClose(png);
  }
  const std::string cmd = "/usr/bin/python3 " TIDEPLAN_SOURCE_DIR "/scripts/report/make_report.py " + s.work.string();
  REQUIRE(std::system(cmd.c_str()) == 0);
  const std::string html = read_text(s.work / "report.html");
  std::size_t images = 0;
  for (std::size_t at = html.find("data:image/png;base64,"); at != std::string::npos;
       at = html.find("data:image/png;base64,", at + 1))
    ++images;
  CHECK(images >= figures.size());
  CHECK(html.find("http://") == std::string::npos);
  CHECK(html.find("https://") == std::string::npos);
  CHECK(html.find("Deploy at") != std::string::npos);
  CHECK(html.find("meet/auv-2") != std::string::npos);
  // The value-function figure as in the study: V 1 h 10 after the window start, 1 h level curves.
  CHECK(read_text(s.work / "export.json").find("\"value_contours\": {\"after_window_start_s\": 4200, \"step_s\": 3600}") !=
        std::string::npos);
  // One arrival time for the best deployment: its optimal path's, as in the trajectory table.
  const MapsArtefact m = read_maps(s.work / "maps.nc");
  REQUIRE(m.trajectories.front().name == "deployment/auv-1");
  CHECK(html.find("arrive at the target at " + format_iso8601(m.trajectories.front().path.arrival) + " UTC") !=
        std::string::npos);
}

TEST_CASE("the report and its figures write durations as the logs do, to the nearest minute") {
  // make_report.py's duration, energy_figures.py's and mission_figures.py's against
  // format_duration (core/clock.hpp), which the stages' logs use; 7190 s once read "1h 60min".
  const fs::path out = fs::temp_directory_path() / ("tideplan-durations-" + std::to_string(::getpid()) + ".txt");
  const std::string cmd = "cd " TIDEPLAN_SOURCE_DIR "/scripts/report && /usr/bin/python3 -c \"import make_report, "
                          "energy_figures, mission_figures\nfor s in (7551.6, 7529, 7190, 3599.6, 5400, 86399, 7230, 7229.6):\n"
                          "    print(make_report.duration(s) + '|' + energy_figures.hours(s) + '|' + "
                          "mission_figures.total_text({'status': 'reached', 'total_s': s}))\" > " +
                          out.string();
  REQUIRE(std::system(cmd.c_str()) == 0);
  std::istringstream lines(read_text(out));
  fs::remove(out);
  for (const double s : {7551.6, 7529.0, 7190.0, 3599.6, 5400.0, 86399.0, 7230.0, 7229.6}) {
    std::string line;
    REQUIRE(std::getline(lines, line));
    const std::string logged = format_duration(s);  // "2h 06min"
    const std::string spaced = logged.substr(0, logged.find('h')) + " h " + logged.substr(logged.find(' ') + 1, 2) + " min";
    CHECK(line == logged + "|" + spaced + "|total " + spaced);
  }
}
