#pragma once
// Provenance carried by every exported product (GeoTIFF metadata, GeoPackage, export.json):
// which scenario, which forecast file and its checksum, which window and vehicle, which
// tideplan.
#include <string>
#include <vector>

#include "core/clock.hpp"
#include "io/exports/geotiff_writer.hpp"
#include "io/scenario/scenario.hpp"

namespace tideplan {

struct ExportProvenance {
  std::string scenario;
  // As found from forecast.path (or the artefact standing in); relative to the product folder
  // when inside it, since the runner publishes the folder under another name (out/NAME).
  std::vector<std::string> forecast_files;
  std::vector<std::string> forecast_sha256;
  UtcSeconds window_start = 0, window_last_departure = 0, horizon_end = 0;
  double vehicle_speed_mps = 1;
  std::string vehicle_name;
  std::string version, git_commit;
  std::string created;  // UTC ISO time of the export
  bool synthetic = false;  // made from tideplan-synth-forecast's forecast (SYNTHETIC_FORECAST)

  // Key/value pairs for GDAL metadata (TIDEPLAN_SCENARIO, FORECAST_FILE, ...).
  RasterMetadata metadata() const;
};

// The forecast files are those of forecast.path; when it names none that exists (a synthetic
// or removed forecast), `fallback` (the flow artefact the products came from) is recorded.
ExportProvenance export_provenance(const Scenario& s, const std::vector<UtcSeconds>& departures,
                                   UtcSeconds horizon_end, const std::string& fallback);

}  // namespace tideplan
