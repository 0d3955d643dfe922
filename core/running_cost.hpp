#pragma once
// What a path costs per second of travel, and the speeds through the water the vehicle may
// choose. Minimum time is one speed at one unit per second: V is then a time to go. With a
// power model the cost is energy: the rate at speed s is time_weight + P(s) (J/s), P the
// vehicle's electrical power, and V the least energy to reach the target by the horizon
// (docs/solver.md, "Energy").
#include <string>
#include <vector>

namespace tideplan {

// Electrical power of a vehicle holding speed s through the water: hotel load (sensors,
// computer, navigation; independent of speed) plus propulsion, which for a streamlined hull at
// constant efficiency goes as the drag power, s^3. Defaults: a light survey AUV of the REMUS-100
// class, 1 kWh of battery for about 22 h at 1.4 m/s (5 km/h), i.e. some 45 W in all at that
// speed, a third of it hotel load.
struct PowerModel {
  double hotel_w = 15;
  double propulsion_w = 30;            // at reference_speed_mps ...
  double reference_speed_mps = 1.4;    // ... and as (s / reference)^exponent elsewhere
  double exponent = 3;
  double power_w(double speed_mps) const;
};

struct RunningCost {
  std::vector<double> speeds_mps;  // candidate speeds through the water, ascending
  std::vector<double> rates;       // cost per second at each speed, non-decreasing, the last > 0
  std::string unit = "s";          // of the value: "s" (a time) or "J"
  double time_weight = 0;          // of an energy cost: the part of each rate that is not power, J/s

  static RunningCost minimum_time(double speed_mps);
  // `count` speeds evenly from min_speed_mps to max_speed_mps (count 1: the maximum alone),
  // each at time_weight_j_per_s + P(s).
  static RunningCost energy(const PowerModel& power, double min_speed_mps, double max_speed_mps, int count,
                            double time_weight_j_per_s);

  double top_speed() const { return speeds_mps.back(); }
  double top_rate() const { return rates.back(); }
  std::size_t count() const { return speeds_mps.size(); }
  // One speed at one unit per second: the time solver's problem, solved as such.
  bool is_minimum_time() const { return speeds_mps.size() == 1 && rates.front() == 1.0; }
  // InputError naming what is wrong (`what`: the key the values came from).
  void check(const std::string& what = "running cost") const;
};

}  // namespace tideplan
