#pragma once
// The forecast current on the solver's Cartesian space-time grid: u, v in m/s along the
// projected x and y axes and the obstacles (land, dry or shallow water, exclusion zones)
// that may change with the tide, at each forecast time. Obstacles are held twice: as the
// water clearance, a signed distance to their true boundary whose zero level is the
// shoreline at sub-cell resolution (what the solver and the trajectories use), and as the
// node flags it implies (clearance <= 0), for maps and for the steady solver.
#include <cstdint>
#include <string>
#include <vector>

#include "core/clock.hpp"
#include "core/grid/plane_grid.hpp"
#include "core/time_bracket.hpp"

namespace tideplan {

struct FlowField {
  PlaneGrid grid;
  std::vector<UtcSeconds> times;     // strictly increasing forecast times
  std::vector<float> u_mps, v_mps;   // [time][y][x]
  std::vector<std::uint8_t> obstacle;  // [time][y][x], 1 = obstacle
  // [time][y][x], metres to the nearest obstacle boundary: > 0 in water, <= 0 in an
  // obstacle. Bilinear between nodes, linear in time between forecast layers.
  std::vector<float> clearance_m;
  std::string crs_wkt;

  std::size_t layer_size() const { return grid.size(); }
  std::size_t at(std::size_t k, int i, int j) const { return k * grid.size() + grid.index(i, j); }
  UtcSeconds first_time() const { return times.front(); }
  UtcSeconds last_time() const { return times.back(); }

  // Bracketing layers and weight of the later one for time t (clamped to the forecast span,
  // which is what "hold the last current" means after the end).
  using Bracket = TimeBracket;
  Bracket bracket(UtcSeconds t) const { return bracket_time(times, t); }

  // Current at every node at time t, linear in time between forecast layers.
  void currents_at(UtcSeconds t, std::vector<float>& u, std::vector<float>& v) const;
  // Water clearance at every node at time t, linear in time between forecast layers (a flat
  // drying between two forecast times closes gradually, as the water depth falls). Where
  // clearance_m is empty (a flow.nc of node flags only, tests), each layer's clearance is the
  // one its flags imply (core/flow/water_clearance.hpp), measured over kFlagClearanceCells cells.
  void clearances_at(UtcSeconds t, std::vector<float>& clearance) const;
  // Obstacle at every node at time t: clearance_at(t) <= 0.
  void obstacles_at(UtcSeconds t, std::vector<std::uint8_t>& mask) const;
  static constexpr int kFlagClearanceCells = 6;
  // Sets the node flags from clearance_m, when it is given.
  void flags_from_clearance();
  // Largest current speed over the whole field (m/s), water cells only.
  double max_speed_mps() const;
  // Whether any node is an obstacle at any time (land, a flat, an exclusion zone).
  bool has_obstacles() const;
};

}  // namespace tideplan
