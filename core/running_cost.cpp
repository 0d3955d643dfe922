#include "core/running_cost.hpp"

#include <cmath>

#include "core/errors.hpp"

namespace tideplan {

double PowerModel::power_w(double s) const {
  return hotel_w + propulsion_w * std::pow(s / reference_speed_mps, exponent);
}

RunningCost RunningCost::minimum_time(double speed_mps) { return {{speed_mps}, {1.0}, "s"}; }

RunningCost RunningCost::energy(const PowerModel& power, double s_min, double s_max, int count, double weight) {
  if (!(power.hotel_w >= 0) || !(power.propulsion_w > 0) || !(power.reference_speed_mps > 0) || !(power.exponent >= 1))
    throw InputError("power model: hotel load >= 0 W, propulsion > 0 W at a reference speed > 0 m/s and an exponent "
                     ">= 1 expected");
  if (!(s_min > 0) || !(s_max >= s_min) || count < 1 || (count > 1 && !(s_max > s_min)))
    throw InputError("speed range: 0 < min <= max and at least one speed expected (two distinct speeds for more)");
  if (!(weight >= 0)) throw InputError("time weight: a cost per second >= 0 expected");
  RunningCost c;
  c.unit = "J";
  c.time_weight = weight;
  for (int k = 0; k < count; ++k) {
    const double s = count == 1 ? s_max : s_min + (s_max - s_min) * k / (count - 1);
    c.speeds_mps.push_back(s);
    c.rates.push_back(weight + power.power_w(s));
  }
  return c;
}

void RunningCost::check(const std::string& what) const {
  if (speeds_mps.empty() || speeds_mps.size() != rates.size())
    throw InputError(what + ": one cost rate per candidate speed expected");
  for (std::size_t k = 0; k < speeds_mps.size(); ++k) {
    if (!(speeds_mps[k] > 0) || (k > 0 && !(speeds_mps[k] > speeds_mps[k - 1])))
      throw InputError(what + ": speeds > 0 m/s in ascending order expected");
    // A faster speed costs at least as much per second: then the top speed's rate prices the
    // time left, the value's continuous extension beyond the reachable set (docs/solver.md).
    if (!(rates[k] >= 0) || (k > 0 && !(rates[k] >= rates[k - 1])))
      throw InputError(what + ": cost rates >= 0 that do not decrease with speed expected");
  }
  if (!(rates.back() > 0)) throw InputError(what + ": the top speed's cost rate must be positive");
}

}  // namespace tideplan
