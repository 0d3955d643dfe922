#pragma once
// The forecast current on the solver's Cartesian space-time grid: u, v in m/s along the
// projected x and y axes and an obstacle mask (land, dry or shallow water, exclusion zones)
// that may change with the tide, at each forecast time.
#include <cstdint>
#include <string>
#include <vector>

#include "core/clock.hpp"
#include "core/plane_grid.hpp"

namespace tideplan {

struct FlowField {
  PlaneGrid grid;
  std::vector<UtcSeconds> times;     // strictly increasing forecast times
  std::vector<float> u_mps, v_mps;   // [time][y][x]
  std::vector<std::uint8_t> obstacle;  // [time][y][x], 1 = obstacle
  std::string crs_wkt;

  std::size_t layer_size() const { return grid.size(); }
  std::size_t at(std::size_t k, int i, int j) const { return k * grid.size() + grid.index(i, j); }
  UtcSeconds first_time() const { return times.front(); }
  UtcSeconds last_time() const { return times.back(); }

  // Bracketing layers and weight of the later one for time t (clamped to the forecast span,
  // which is what "hold the last current" means after the end).
  struct Bracket {
    std::size_t k0, k1;
    double w1;
  };
  Bracket bracket(UtcSeconds t) const;

  // Current at every node at time t, linear in time between forecast layers.
  void currents_at(UtcSeconds t, std::vector<float>& u, std::vector<float>& v) const;
  // Obstacle at every node at time t: an obstacle in either bracketing layer counts, so a
  // flat that dries between two forecast times is closed from the earlier one (safe side).
  void obstacles_at(UtcSeconds t, std::vector<std::uint8_t>& mask) const;
  // Largest current speed over the whole field (m/s), water cells only.
  double max_speed_mps() const;
};

}  // namespace tideplan
