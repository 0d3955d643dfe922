#include "io/stages/internal_step_check.hpp"

#include <algorithm>
#include <cstdio>
#include <vector>

#include "core/solver/value_solver.hpp"
#include "io/log.hpp"

namespace tideplan {

void warn_of_short_internal_step(const Scenario& s, const FlowField& flow, const DepartureWindow& window) {
  if (!(s.solver.internal_step_s > 0)) return;
  SolverSettings automatic = s.solver;
  automatic.internal_step_s = 0;
  std::vector<double> speeds = s.speeds();
  if (s.vehicle.energy) speeds.push_back(s.vehicle.energy_cost().top_speed());
  for (std::size_t k = 0; k < speeds.size(); ++k) {
    if (std::find(speeds.begin(), speeds.begin() + k, speeds[k]) != speeds.begin() + k) continue;  // warned of
    const double asked_s = internal_step_s(flow, speeds[k], window, s.solver);
    const double auto_s = internal_step_s(flow, speeds[k], window, automatic);
    if (!(asked_s < 0.75 * auto_s)) continue;
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "%s: solver.internal_step %.0f s is shorter than the automatic %.0f s at %.2f m/s: next to "
                  "the target V may come out short (docs/solver.md, \"Internal step\")",
                  s.file.string().c_str(), asked_s, auto_s, speeds[k]);
    Log::warn(buf);
  }
}

}  // namespace tideplan
