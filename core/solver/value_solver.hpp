#pragma once
// The value-function solvers.
//
// solve_value_function: V(t, x) at every departure of the window by one backward march in
// time with a semi-Lagrangian dynamic-programming step (docs/solver.md).
// solve_steady_value: the steady problem with a frozen current, by Gauss-Seidel fast
// sweeping with an upwind local solver; used for the hold_last terminal condition and for
// forecasts with a single time.
#include <cstdint>
#include <functional>
#include <vector>

#include "core/departure_window.hpp"
#include "core/flow/flow_field.hpp"
#include "core/running_cost.hpp"
#include "core/solver/solver_settings.hpp"
#include "core/target.hpp"
#include "core/value_function.hpp"

namespace tideplan {

using ProgressFn = std::function<void(double fraction_done)>;

// The value on the target disc as a function of the arrival time: V = g(t) there instead of
// 0, so that arriving at t costs g(t) more. A multi-stage mission's stage k has
// g_k(t) = survey_k + V_{k+1}(t + survey_k, site_k) (core/solver/stage_target_value.hpp);
// values >= the unreachable M mean the mission cannot go on from there, and g is never
// negative (negative values count as 0). Empty: g = 0. It is called from every solver
// thread, so it must not modify shared state.
using TargetValue = std::function<double(UtcSeconds arrival)>;

struct SolveReport {
  double internal_step_s = 0;
  int internal_steps = 0;
  double unreachable_s = 0;
  int steady_sweeps = 0;  // when a steady solve was part of it
  // The finer grid next to the target (core/solver/target_refinement.hpp): its nodes and
  // spacing; 0 where none was marched.
  std::size_t refined_nodes = 0;
  double refined_spacing_m = 0;
};

// `target_value`: see TargetValue. It needs a forecast with several times and the
// `unreachable` terminal condition (InputError otherwise): a steady solve has no arrival time.
ValueFunction solve_value_function(const FlowField& flow, const TargetDisc& target,
                                   double speed_mps, const DepartureWindow& window,
                                   const SolverSettings& settings, const ProgressFn& progress = {},
                                   SolveReport* report = nullptr, const TargetValue& target_value = {});

struct SteadyReport {
  int sweeps = 0;
  double last_change_s = 0;
  bool converged = false;
};

// Steady least time (s) to the target with the current (u, v) frozen; cells from which the
// target cannot be reached (obstacles, cells cut off by currents stronger than the vehicle)
// hold `unreachable_s`. `clearance`: the water clearance (core/flow/water_clearance.hpp) that
// agrees with `obstacle`; null: the one the flags imply.
std::vector<float> solve_steady_value(const PlaneGrid& grid, const float* u_mps, const float* v_mps,
                                      const std::uint8_t* obstacle, const TargetDisc& target,
                                      double speed_mps, double unreachable_s,
                                      const SolverSettings& settings, SteadyReport* report = nullptr,
                                      const float* clearance = nullptr);

// Gauss-Seidel sweeps of the semi-Lagrangian update on a steady problem, in place, from a
// first guess V (+inf on obstacles and unreachable cells; any value inside the target).
// Returns the number of sweeps.
int refine_steady_semi_lagrangian(const PlaneGrid& g, const float* u, const float* v, const float* clearance,
                                  const TargetDisc& target, double r, double step_length_m, double tolerance_s,
                                  int max_sweeps, std::vector<float>& V);

// Longest move of one internal step: max_step_length_m, and where the flow has obstacles at
// most max_step_cells cells (a cap for following shores, which in open water only adds steps).
double step_length_m(const SolverSettings& settings, const PlaneGrid& grid, bool has_obstacles);

// The internal step solve_value_function takes over `window`'s departures: settings'
// internal_step_s, or the step that moves the vehicle at most step_length_m, dividing the
// departure step.
double internal_step_s(const FlowField& flow, double speed_mps, const DepartureWindow& window,
                       const SolverSettings& settings);

// Unreachable value M for a window when the settings leave it automatic.
double unreachable_value_for(const DepartureWindow& window, const SolverSettings& settings);

// The same with the vehicle choosing its speed through the water as well as its heading, each
// second at speed s costing cost.rates[s] (core/running_cost.hpp): V is the least cost (in
// cost.unit) to reach the target by the horizon, M and the cap priced at the top speed's rate.
// RunningCost::minimum_time(r) is the solve above, bit for bit. Another cost needs a forecast with
// several times, the `unreachable` terminal condition and a target without a value (InputError);
// flown approaches (core/solver/target_approach.hpp) are for minimum time only.
ValueFunction solve_value_function(const FlowField& flow, const TargetDisc& target, const RunningCost& cost,
                                   const DepartureWindow& window, const SolverSettings& settings,
                                   const ProgressFn& progress = {}, SolveReport* report = nullptr);

// Bytes the time-dependent solve needs for a flow of `flow_times` layers and the value
// function of `departures` layers (docs/solver.md gives the per-point figure).
double solver_memory_bytes(const PlaneGrid& grid, std::size_t flow_times, std::size_t departures,
                           std::size_t speeds);

// Smallest T >= 0 at which a vehicle of speed r drifting with the constant current (wx, wy)
// can be within radius R of a point displaced by (dx, dy); +inf when it never can. The exact
// value of case 1 (uniform steady current, any strength), also the local solver's travel time.
double arrival_time_uniform(double dx, double dy, double wx, double wy, double r, double R);

}  // namespace tideplan
