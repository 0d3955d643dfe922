#pragma once
// A second independent reference for least times, for short paths next to the target: the
// best of a two-parameter family of steering laws, heading theta(t) = theta0 + rate (t - t0)
// held from the source until the vehicle enters the disc, integrated in the flow field
// (bilinear in space over all four nodes, as the file defines it, linear in time) by the
// midpoint rule in steps of `step_s`, a step ending in an obstacle (water clearance <= 0)
// ending the try. Every try is a feasible path, so the best is an upper bound on the least
// time; on a path of a few hundred metres the optimal heading turns smoothly and the family
// comes within a fraction of a percent of it.
//
// Why a second reference: the graph search (reference_least_time.hpp) moves along straight
// edges between nodes, and where the current nearly equals the vehicle's speed only a narrow
// cone of ground tracks is feasible, which no edge to the disc may lie in; next to the Sado
// target, in the flood and the ebb, it came out up to 30 % long where this family found the
// way. Shares no code with the solver or with the graph search.
#include <array>
#include <vector>

#include "core/flow/flow_field.hpp"
#include "core/target.hpp"

namespace tideplan::test {

struct ShootingOptions {
  double step_s = 1;             // integration step
  double max_time_s = 3600;      // tries longer than this count as failed
  double heading_step_deg = 2;   // first pass: theta0 every this many degrees ...
  double rate_max_deg_s = 0.25;  // ... and rates in [-max, max] ...
  double rate_step_deg_s = 0.01;  // ... every this much; then a local refinement
};

class ShootingReference {
 public:
  ShootingReference(const FlowField& flow, const TargetDisc& target, double speed_mps,
                    const ShootingOptions& options = {});
  // Best time from (t0, x, y) into the disc over the family; +inf when no try arrives.
  double least_time(double t0, double x, double y) const;
  std::vector<double> least_times(const std::vector<std::array<double, 3>>& queries) const;

 private:
  bool current(double t, double x, double y, double& u, double& v) const;
  bool in_water(double t, double x, double y) const;
  double try_law(double t0, double x, double y, double theta0, double rate, double limit) const;
  const FlowField& flow_;
  TargetDisc target_;
  double r_;
  ShootingOptions opt_;
};

}  // namespace tideplan::test
