#include "core/solver_settings.hpp"

#include "core/errors.hpp"

namespace tideplan {

SolverSettings SolverSettings::preset(const std::string& name) {
  SolverSettings s;
  if (name == "default") return s;
  if (name == "fast") {
    s.max_step_length_m = 500;
    s.steady_tolerance_s = 1e-2;
    return s;
  }
  if (name == "accurate") {
    s.max_step_length_m = 150;
    s.steady_tolerance_s = 1e-4;
    return s;
  }
  throw InputError("unknown solver preset '" + name + "': expected fast, default or accurate");
}

}  // namespace tideplan
