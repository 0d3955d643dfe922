#pragma once
// forecast.nc: the model forecast as CF quantities on the model's own grid, over the span the
// scenario needs (docs/artefacts.md). Written by tideplan-ingest, read by tideplan-regrid.
#include <filesystem>
#include <optional>

#include "io/artefacts/artefact_common.hpp"
#include "io/readers/model_forecast.hpp"

namespace tideplan {

struct ForecastArtefact {
  ModelForecast forecast;
  std::optional<UtcSeconds> window_start;  // window.start: low_tide, as ingest resolved it
};

// Atomically (temporary name, then rename).
void write_forecast(const std::filesystem::path& path, const ForecastArtefact& a, const Provenance& prov);
ForecastArtefact read_forecast(const std::filesystem::path& path);

}  // namespace tideplan
