#pragma once
// An independent reference for the least time with travel depths (docs/depth.md): a forward
// label-setting search (Dijkstra on the earliest arrival, with an A* bound) over states (depth,
// node) of the flow grid, sharing no code with the solver: it reads only each depth's
// FlowField arrays (grid, times, u, v, clearance) and does its own interpolation.
//
// Edges: within a depth, straight edges from a node to node + (a, b) for every primitive
// integer vector with max(|a|, |b|) <= K (K = 3: 32 headings), cut into legs of at most
// max_leg_m; on a leg the vehicle holds its course along the leg as fast as it can, ground
// speed d.v + sqrt(r^2 - |v|^2 + (d.v)^2) with v the current at the leg's midpoint (bilinear over
// the cell's water corners, linear in time) at the leg's mid-time; obstacles (the clearance,
// bilinear, linear in time, <= 0) sampled every obstacle_step_m at the time the vehicle passes.
// From nodes within K cells of the disc also straight edges to disc_edge_points points round its
// edge; a leg entering the disc ends the search at the crossing. Between depths: from (k, p) at t
// to (j, p) at t + |z_k - z_j| / vertical speed, where p is water at depth j then: the vehicle
// holds its place while it climbs or dives (the solver lets it drift with the current instead:
// at most tens of metres over the Sado job's changes of 13 to 33 s).
//
// Waiting: where a way on from a state is blocked, or slower than a wait plus the quickest
// crossing there can be, the state is left again by it every wait_step_s while the vehicle can
// hold station there (the waiting of tests/support/reference_least_time.hpp); no drifting. Nodes only at the flow's own nodes (paths along a
// bank keep up to half a cell off it: the reference is a little long there, the same with and
// without the choice of depth, so that differences between the two are what to compare).
#include <cstddef>
#include <limits>
#include <vector>

#include "core/flow/flow_field.hpp"
#include "core/target.hpp"
#include "core/travel_depths.hpp"

namespace tideplan::test {

struct DepthReferenceOptions {
  int K = 3;
  double max_leg_m = 50;
  double obstacle_step_m = 20;
  int disc_edge_points = 64;
  bool change_depth = true;  // false: each depth held throughout
  // Where a way on is blocked (a current too strong, a flat still dry, a depth too shallow) or
  // slow, the vehicle holds station (where |v| < r) and tries it again this much later; 0 = never.
  double wait_step_s = 600;
};

class ReferenceDepthTime {
 public:
  // flows[k] at depths.depths_m[k]; all must outlive this object.
  ReferenceDepthTime(const std::vector<const FlowField*>& flows, const TravelDepths& depths, const TargetDisc& target,
                     double speed_mps, const DepthReferenceOptions& options = {});
  // Least time (s) from node (i, j) at depth k leaving at t0, arriving by `deadline` (absolute);
  // +inf when none.
  double least_time(double t0, int i, int j, std::size_t k, double deadline) const;

 private:
  struct Direction {
    int a, b;
    double ux, uy, length_m;
    int legs, samples;
  };
  // Where (fi, fj, t) falls in depth k's field: the four corners of its cell at the two forecast
  // layers around t (flat indices), their bilinear weights and the later layer's weight.
  struct Sample {
    bool inside = false;
    std::size_t q0[4] = {}, q1[4] = {};
    double weight[4] = {}, w = 0;
    double at(const std::vector<float>& field, int c) const { return (1 - w) * field[q0[c]] + w * field[q1[c]]; }
  };
  Sample locate(std::size_t k, double fi, double fj, double t) const;
  bool current(std::size_t k, double fi, double fj, double t, double& u, double& v) const;
  double clearance(std::size_t k, double fi, double fj, double t) const;
  // Time to cross a straight edge from (fi0, fj0) to (fi1, fj1) at depth k leaving at t: +inf when
  // blocked. Entering the disc: `entered` set and the time to the crossing returned.
  double crossing(std::size_t k, double fi0, double fj0, double fi1, double fj1, double ux, double uy, double length_m,
                  int legs, int samples, double t, bool& entered) const;

  std::vector<const FlowField*> flows_;
  TravelDepths depths_;
  TargetDisc target_;
  double r_, vmax_ = 0;
  DepthReferenceOptions opt_;
  std::vector<Direction> dirs_;
};

}  // namespace tideplan::test
