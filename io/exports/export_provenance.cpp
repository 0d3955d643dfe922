#include "io/exports/export_provenance.hpp"

#include <ctime>

#include "io/file_checksum.hpp"
#include "io/readers/forecast_files.hpp"
#include "tideplan/version.hpp"

namespace tideplan {

RasterMetadata ExportProvenance::metadata() const {
  std::string files, sums;
  for (std::size_t k = 0; k < forecast_files.size(); ++k) {
    if (k) files += ';', sums += ';';
    files += forecast_files[k];
    sums += forecast_sha256[k];
  }
  char speed[32];
  std::snprintf(speed, sizeof speed, "%.3f", vehicle_speed_mps);
  return {{"TIDEPLAN_SCENARIO", scenario},
          {"FORECAST_FILE", files},
          {"FORECAST_SHA256", sums},
          {"WINDOW_START", format_iso8601(window_start)},
          {"WINDOW_LAST_DEPARTURE", format_iso8601(window_last_departure)},
          {"HORIZON_END", format_iso8601(horizon_end)},
          {"VEHICLE_NAME", vehicle_name},
          {"VEHICLE_SPEED_MPS", speed},
          {"TIDEPLAN_VERSION", version},
          {"TIDEPLAN_GIT_COMMIT", git_commit},
          {"CREATED", created},
          {"SYNTHETIC_FORECAST", synthetic ? "YES" : "NO"}};
}

ExportProvenance export_provenance(const Scenario& s, const std::vector<UtcSeconds>& departures,
                                   UtcSeconds horizon_end, const std::string& fallback) {
  ExportProvenance p;
  p.scenario = s.name;
  try {
    for (const auto& f : expand_forecast_path(s.forecast.path)) p.forecast_files.push_back(f.string());
  } catch (const std::exception&) {
    p.forecast_files.clear();
  }
  if (p.forecast_files.empty()) p.forecast_files.push_back(fallback);
  for (auto& f : p.forecast_files) {
    p.forecast_sha256.push_back(sha256_file_hex(f));
    const auto inside = std::filesystem::path(f).lexically_normal().lexically_relative(s.work_dir.lexically_normal());
    if (!inside.empty() && *inside.begin() != "..") f = inside.string();
  }
  p.synthetic = s.forecast.synthetic.enabled;
  p.window_start = departures.front();
  p.window_last_departure = departures.back();
  p.horizon_end = horizon_end;
  p.vehicle_speed_mps = s.vehicle.speed_mps;
  p.vehicle_name = s.vehicle.name;
  p.version = kVersion;
  p.git_commit = kGitCommit;
  p.created = format_iso8601(double(std::time(nullptr)));
  return p;
}

}  // namespace tideplan
