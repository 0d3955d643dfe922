#pragma once
// What the derive stage makes of an ensemble of forecasts (docs/ensembles.md): statistics of V
// over the members per departure and cell (ensemble.nc), and the central plan flown in each
// member's currents with the rendezvous odds (maps.nc). The robust deployment maps are map
// layers of DerivedProducts like the others.
#include <optional>
#include <string>
#include <vector>

#include "core/clock.hpp"
#include "core/grid/plane_grid.hpp"

namespace tideplan {

enum class MemberStatistic { mean, p90, worst };
inline const char* statistic_name(MemberStatistic s) {
  return s == MemberStatistic::p90 ? "p90" : s == MemberStatistic::worst ? "worst" : "mean";
}

// V's statistics over the members, [departure][y][x], on the central run's departures.
struct EnsembleValueStatistics {
  PlaneGrid grid;
  std::vector<UtcSeconds> departures;
  int members = 0;
  std::vector<float> mean_s;    // NaN where a member cannot arrive
  std::vector<float> spread_s;  // standard deviation over the members (same cells)
  std::vector<float> p90_s;     // nearest rank: ceil(0.9 n)-th smallest; NaN when that member cannot arrive
  std::vector<float> worst_s;   // NaN where a member cannot arrive
  std::vector<float> arrive_probability;    // fraction of members that reach the target by the horizon
  std::optional<UtcSeconds> deadline;
  std::vector<float> deadline_probability;  // fraction arriving by the deadline; empty without one
};

// The central forecast's best deployment flown in each member's currents.
struct PlanUnderMembers {
  double x_m = 0, y_m = 0;
  UtcSeconds departure = 0;
  double central_time_s = 0;  // V of the central forecast: what the plan promises
  // The robust departure from the same cell and the statistic of V there (NaN: none).
  UtcSeconds robust_departure = 0;
  double robust_time_s = 0;
  // Per member (1-based member k at k - 1), the time to the target; NaN where it did not arrive:
  std::vector<double> own_feedback_s;   // steered by the member's own value function
  std::vector<double> plan_headings_s;  // the central plan's headings, then homing (docs/ensembles.md)
};

// Per rendezvous follower with a chosen start: how often it arrives within the band of the
// leader's arrival when both steer by the member's value functions.
struct RendezvousOdds {
  std::string plan, follower;
  double band_s = 0;
  int members = 0;           // members with both value functions
  double probability = 0;    // fraction of members whose arrivals differ by at most band_s
  std::vector<double> mismatch_s;  // per member: follower's arrival minus leader's; NaN: one does not arrive
};

struct EnsembleSummary {
  int members = 0;
  MemberStatistic statistic = MemberStatistic::mean;
  std::optional<UtcSeconds> deadline;
  std::optional<PlanUnderMembers> plan;
  std::vector<RendezvousOdds> rendezvous;
};

}  // namespace tideplan
