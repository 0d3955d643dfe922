#pragma once
// Scenario YAML for the ingest and regrid tests: a forecast, a lon/lat box, a target and a
// window, with any further lines appended.
#include <cstdio>
#include <string>

namespace tideplan::test {

struct ScenarioText {
  std::string forecast, layout = "delft3d", work_dir;
  double lon_min = 0, lon_max = 0, lat_min = 0, lat_max = 0;
  double target_lon = 0, target_lat = 0;
  std::string window_start = "2018-09-10T01:00Z", duration = "2h", extra;
  std::string window_extra;    // further lines of the window section, indented
  std::string forecast_extra;  // further lines of the forecast section, indented
  double resolution_m = 100;

  std::string yaml() const {
    char buf[2048];
    std::snprintf(buf, sizeof buf,
                  "work_dir: %s\nforecast:\n  path: %s\n  layout: %s\n%sarea:\n  lon_min: %.8f\n  lon_max: %.8f\n"
                  "  lat_min: %.8f\n  lat_max: %.8f\n  resolution_m: %g\ntarget:\n  lon: %.8f\n  lat: %.8f\n"
                  "  radius_m: 100\nwindow:\n  start: %s\n  duration: %s\n  departure_step: 10min\n",
                  work_dir.c_str(), forecast.c_str(), layout.c_str(), forecast_extra.c_str(), lon_min, lon_max, lat_min, lat_max,
                  resolution_m, target_lon, target_lat, window_start.c_str(), duration.c_str());
    return buf + window_extra + extra;
  }
};

}  // namespace tideplan::test
