#pragma once
// A forecast as every model reader delivers it, whatever the layout: CF quantities at the
// model's cell centres on its own curvilinear grid. East/north currents (already rotated
// from the model's grid directions), water level, bed depth and a time-varying wet mask.
// Arrays are row-major [row][col] (rows along the model's eta/N/y index), with time first.
#include <cstdint>
#include <string>
#include <vector>

#include "core/clock.hpp"

namespace tideplan {

struct ModelGrid {
  int rows = 0, cols = 0;
  std::vector<double> lon_deg, lat_deg;  // cell centres; NaN where the model gives none
  // 1 = a model cell (water at least sometimes); 0 = permanent land or not part of the model.
  std::vector<std::uint8_t> in_domain;
  std::vector<float> bed_depth_m;  // below the model's reference level, positive down; may be empty

  std::size_t size() const { return static_cast<std::size_t>(rows) * cols; }
  std::size_t index(int row, int col) const { return static_cast<std::size_t>(row) * cols + col; }
};

// Fields at a run of forecast times, [time][row][col].
struct ModelState {
  static constexpr double kBytesPerValue = 3 * sizeof(float) + 1;  // east, north, level, wet

  std::vector<float> east_mps, north_mps;  // 0 where not wet
  std::vector<float> water_level_m;        // above the model's reference level; may be empty
  std::vector<std::uint8_t> wet;           // 1 = water that flows at that time

  // Room for `count` more times of `cells` values each, all dry with no current; the index
  // of the first new value.
  std::size_t append_times(std::size_t count, std::size_t cells) {
    const std::size_t base = wet.size(), size = base + count * cells;
    east_mps.resize(size);
    north_mps.resize(size);
    water_level_m.resize(size);
    wet.resize(size);
    return base;
  }
};

struct ModelForecast {
  std::string layout;                 // "delft3d", "roms", "cf"
  std::vector<std::string> sources;   // the files read
  bool synthetic = false;             // a source said it is synthetic
  ModelGrid grid;
  std::vector<UtcSeconds> times;      // strictly increasing
  ModelState state;
};

}  // namespace tideplan
