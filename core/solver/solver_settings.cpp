#include "core/solver/solver_settings.hpp"

#include "core/errors.hpp"

namespace tideplan {

SolverSettings SolverSettings::preset(const std::string& name) {
  SolverSettings s;
  if (name == "default") return s;
  // With bicubic values the interpolation error falls with fewer, longer steps until holding
  // a heading over a step costs more: 500 m is best on the Sado grid and on exact case 2
  // (docs/solver.md), so `accurate` differs from the default only in the steady solver.
  if (name == "fast") {
    s.max_step_length_m = 700;
    s.steady_tolerance_s = 1e-2;
    return s;
  }
  if (name == "accurate") {
    s.steady_tolerance_s = 1e-4;
    return s;
  }
  throw InputError("unknown solver preset '" + name + "': expected fast, default or accurate");
}

}  // namespace tideplan
