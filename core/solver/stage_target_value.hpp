#pragma once
// The value on a mission stage's site (docs/solver.md, "Targets with a value"): surveying
// the site for `survey_s`, then the rest of the mission from it,
//   g(t) = survey + V_next(t + survey, site),
// with V_next the next stage's value function, taken at the site's centre (where the
// survey ends), bilinear in space and linear in time between its departure layers. With
// `may_wait` the vehicle may also start the survey later than it arrives:
//   g(t) = min over s >= t of (s - t) + survey + V_next(s + survey, site).
// Where V_next is unreachable (at a corner of the site's cell, or after its last departure)
// g is V_next's unreachable value M, so the stage's solver marks those arrivals as unreachable.
#include "core/solver/value_solver.hpp"
#include "core/value_function.hpp"

namespace tideplan {

TargetValue stage_target_value(const ValueFunction& next, double site_x_m, double site_y_m, double survey_s,
                               bool may_wait);

}  // namespace tideplan
