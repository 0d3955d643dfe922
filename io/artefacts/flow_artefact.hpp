#pragma once
// flow.nc: the forecast current on the solver's Cartesian space-time grid (docs/artefacts.md).
#include <filesystem>
#include <optional>

#include "core/flow/flow_field.hpp"
#include "io/artefacts/artefact_common.hpp"

namespace tideplan {

struct FlowHeader {
  PlaneGrid grid;
  std::size_t times = 0;
};

// Dimensions only, so that a grid too large for memory is refused before anything is read.
FlowHeader read_flow_header(const std::filesystem::path& path);
// Reads and validates: regular axes, increasing times, finite currents in water cells.
FlowField read_flow(const std::filesystem::path& path);
// Atomically (temporary name, then rename). `window_start`, when known, is recorded.
void write_flow(const std::filesystem::path& path, const FlowField& flow, const Provenance& prov,
                std::optional<UtcSeconds> window_start = std::nullopt);
// The window start a regrid stage recorded (window.start: low_tide), if any.
std::optional<UtcSeconds> read_flow_window_start(const std::filesystem::path& path);

}  // namespace tideplan
