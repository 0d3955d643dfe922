#include "io/scenario/energy_spec.hpp"

#include "core/errors.hpp"

namespace tideplan {

void read_energy(const ScenarioFile& f, Scenario& s) {
  // Read whether or not they are used, so that a typo fails before an energy plan is asked for.
  EnergySpec e;
  e.time_weight_j_per_s = f.non_negative("vehicle.cost.time_weight_j_per_s");
  e.min_speed_mps = f.positive_at_most("vehicle.cost.min_speed_mps", s.vehicle.speed_mps, "m/s (vehicle.speed_mps)");
  e.speeds = f.integer("vehicle.cost.speeds");
  if (e.speeds < 1 || e.speeds > 32) f.fail("vehicle.cost.speeds", "a number of candidate speeds from 1 to 32");
  if (e.speeds > 1 && !(e.min_speed_mps < s.vehicle.speed_mps))
    f.fail("vehicle.cost.min_speed_mps", "a speed below vehicle.speed_mps (or vehicle.cost.speeds: 1)");
  if (!f.is_null("vehicle.cost.battery_wh"))
    e.battery_wh = f.positive_at_most("vehicle.cost.battery_wh", 1e6, "Wh");
  for (std::size_t k = 0; k < f.list_size("vehicle.cost.pareto_time_weights"); ++k) {
    const std::string key = "vehicle.cost.pareto_time_weights[" + std::to_string(k) + "]";
    const double w = f.positive_at_most(key, 1e6, "J/s");
    if (w == e.time_weight_j_per_s || (!e.pareto_time_weights.empty() && !(w > e.pareto_time_weights.back())))
      f.fail(key, "time weights in ascending order, other than vehicle.cost.time_weight_j_per_s");
    e.pareto_time_weights.push_back(w);
  }
  if (e.pareto_time_weights.size() > 8) f.fail("vehicle.cost.pareto_time_weights", "at most 8 time weights");
  e.power.hotel_w = f.non_negative("vehicle.power.hotel_w");
  e.power.propulsion_w = f.positive_at_most("vehicle.power.propulsion_w", 1e6, "W");
  e.power.reference_speed_mps = f.positive_at_most("vehicle.power.reference_speed_mps", 20, "m/s");
  e.power.exponent = f.number("vehicle.power.exponent");
  if (!(e.power.exponent >= 1 && e.power.exponent <= 5))
    f.fail("vehicle.power.exponent", "an exponent from 1 to 5 (3: drag power)");
  if (f.flag("vehicle.cost.energy")) s.vehicle.energy = e;
}

}  // namespace tideplan
