#pragma once
// The energy plan as a product (docs/energy.md): the deployment of least energy within the
// candidate area, flown by its speed schedule, against the minimum-time plan at full speed from
// the same place, as planners/energy_products.hpp makes it and maps.nc, export.json and the
// report carry it.
#include <optional>
#include <vector>

#include "core/clock.hpp"

namespace tideplan {

// One point of the time-energy trade-off from the energy plan's place: the least-cost plan at a
// time weight, flown, with the energy it uses (its cost less the weight times its time).
struct ParetoPoint {
  double time_weight_j_per_s = 0;
  UtcSeconds departure = 0;
  double travel_s = 0, energy_j = 0;  // NaN when the path was lost
};

struct EnergyPlan {
  int i = 0, j = 0;
  double x_m = 0, y_m = 0;
  std::size_t candidates = 0;    // candidate cells that can reach the target
  double time_weight_j_per_s = 0;  // the cost is energy plus this times the time (0: energy alone)
  std::optional<double> battery_wh;
  // Leaving at t*_E: the least cost E(t*_E, x) and what its path flown by the speed schedule uses
  // and takes (J, s; NaN when the path was lost).
  UtcSeconds departure = 0;
  double predicted_j = 0, used_j = 0, travel_s = 0;
  double min_speed_mps = 0, max_speed_mps = 0;  // the schedule's range along the path
  // The minimum-time plan from the same place: leaving at t*, V(t*, x) at full speed, and its
  // cost at the full speed's rate.
  UtcSeconds time_plan_departure = 0;
  double time_plan_s = 0, time_plan_j = 0;
  // The plan's own time weight first, then vehicle.cost.pareto_time_weights'; the minimum-time
  // plan above is the trade-off's other end.
  std::vector<ParetoPoint> pareto;
  double saving() const { return 1 - predicted_j / time_plan_j; }  // share of the full-speed plan's energy saved
};

}  // namespace tideplan
