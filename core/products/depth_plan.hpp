#pragma once
// What choosing the travel depth gains over the cells that can reach the target
// (planners/depth_products.hpp): the maps are layers; this is their summary for the report.
#include <vector>

namespace tideplan {

// The depth to dive to at every departure of the window (a map per departure): [departure][y][x],
// m below the surface, NaN where no depth reaches the target.
struct DepthByDeparture {
  std::vector<double> departures;  // UTC seconds
  std::vector<float> depth_m;
};

struct DepthSummary {
  std::vector<double> depths_m;
  double vertical_speed_mps = 0;
  std::size_t cells = 0;  // that reach the target at some depth
  // Choosing the depth against the best single depth held throughout, at each one's t*: s.
  double median_saving_s = 0, p95_saving_s = 0, max_saving_s = 0;
  std::size_t cells_saving_minute = 0;  // where it saves more than a minute
  double max_saving_share = 0;          // of the fixed depth's time
  int max_saving_i = 0, max_saving_j = 0;
  // Against the plan on the depth-averaged current (value.nc, as a 2-D plan sees it): s, and the
  // share of cells where that plan's time is more than a minute off the depth plan's.
  double median_vs_average_s = 0;
  std::size_t cells_average_off_minute = 0;
  // Cells whose best start depth at t* is each depth.
  std::vector<std::size_t> cells_starting_at;
  // The depth plan: the candidate cell of least L, its path flown choosing the depth (the
  // trajectory "depth/<vehicle>"), and the best single depth held from there.
  bool planned = false;
  double x_m = 0, y_m = 0, departure = 0;
  double start_depth_m = 0, predicted_s = 0, flown_s = 0;
  int depth_changes = 0;
  double fixed_depth_m = 0, fixed_departure = 0, fixed_s = 0;  // fixed_s NaN: no single depth reaches
};

}  // namespace tideplan
