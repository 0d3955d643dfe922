#pragma once
// An independent reference for least times V(t0, x0): a time-dependent forward
// label-setting search (Dijkstra on the earliest arrival time, with an A* bound) over the
// nodes of the flow grid, sharing no code with the solvers: it reads only the arrays of a
// FlowField (grid, times, u, v, obstacle flags, clearance) and does its own interpolation.
// For tests: one search per query, slow, but simple enough to be checked by eye; it
// converges to the least time as the set of headings K grows and the legs shorten.
//
// Graph. Nodes are the grid nodes; from a node, edges go to node + (a, b) for every
// primitive integer vector with max(|a|, |b|) <= K (K = 2: 16 headings, K = 5: 80, K = 7:
// 144). A source off the nodes is joined by straight edges to every node of the
// 2K x 2K box of nodes around it.
//
// Edge time, leaving at t. The edge is cut into legs of at most max_leg_m. On a leg the
// vehicle holds its course along the leg (unit direction d) as fast as it can: with v the
// current at the leg's midpoint (bilinear in space over the cell's water corners,
// renormalised, since the currents a flow file holds at obstacle nodes - dry flats, land -
// are not what the vehicle meets; linear in time, held before the first and after the last
// forecast time), its ground speed is s = d.v + sqrt(r^2 - |v|^2 + (d.v)^2),
// taken at the leg's mid-time (iterated time_iterations times); a leg slower than
// max_step_time_s is integrated in time steps of that length (so a vehicle crawling against
// the tide does not see the current of hours later). The edge is infeasible when the root's
// argument is negative or s <= 0 anywhere on it.
//
// Obstacles. Each leg is sampled at most obstacle_step_m apart (both ends included) at the
// time the vehicle passes; a sample is in an obstacle when the water clearance there
// (bilinear in space, linear in time) is <= 0, or, when the FlowField has no clearance, when
// the nearest node is flagged (in either forecast layer bracketing the time, or in the
// nearest one, per flags_either_layer). Points off the grid are obstacles. An edge whose box
// of nodes holds no obstacle in the layers it spans is clear without sampling (exact: a
// bilinear interpolant of positive values is positive).
//
// Target. The search ends at the disc's edge: when a leg enters the disc the arrival is the
// time to the crossing point, and only the part of the leg before it must be in water. A
// source inside the disc has V = 0.
//
// Validity of label setting (the FIFO ASSUMPTION). Dijkstra settles a node at its earliest
// arrival and expands it from that time only. That is exact when every edge is FIFO: leaving
// later never arrives earlier (t + tau(t) non-decreasing), so arriving at a node earlier is
// never worse, i.e. waiting never helps. A single leg is FIFO here (its current is taken at
// one point, so of two vehicles on it the earlier stays ahead); an edge or a path is FIFO as
// long as the current varies slowly over the time of one edge (tidal currents changing over
// hours, edges of minutes) and is weaker than r, so that the vehicle can hold station. We
// ASSUME that, and soften the two ways it fails:
//  - Waiting. A blocked edge may open later (the current against it slackens, a flat floods).
//    Where the vehicle can hold station (|v| < r at the node, in water) a settled node is
//    re-expanded every wait_step_s for as long as it can hold (|v| is convex in time between
//    forecast layers: checked at the step's ends and the layers between), along the edges on
//    which leaving later may still pay: blocked by the current or by an intertidal obstacle,
//    or slower than a wait step plus the quickest possible crossing, towards a node not
//    settled yet or the disc.
//  - Drifting. Where |v| >= r the vehicle cannot wait; it may do better to arrive at a node
//    later, or to drift along an edge slowly (heading against the current: the slower root
//    s = d.v - sqrt(...)). With drift_step_s > 0, a node where |v| >= r at some time is
//    settled again by any arrival at least drift_step_s after its last one that holding
//    station could not have matched, and from a node where |v| >= r edges are also tried at
//    that slowest speed.
// Both are discretised (steps of wait_step_s and drift_step_s, the two extreme speeds), so in
// currents comparable to r the reference is the time of a feasible path, an upper bound, not
// necessarily the least time. LeastTimeResult::max_current_ratio tells when a path met such a
// current (|v| / r >= 1 somewhere along it). Measured (tests/test_reference_least_time.cpp):
// on exact case 2 with a tide of 1.5 m/s for r = 1 most sources are within 1 %, a few are far
// off (tens of %); on the Sado job, switching waiting and drifting off changes no sample.
//
// Refinement (ReferenceOptions::refine) and edges to the disc's edge (disc_edge_points): see
// there; both were added when the Sado job showed where the plain graph was long.
//
// Errors otherwise: the reference is the time of a real path in the interpolated current, so
// it is an upper bound on the least time up to the interpolation and leg discretisation; its
// excess from the heading discretisation is at most 1 / cos(dtheta / 2) - 1 for the largest
// gap dtheta between headings (K = 5: atan(1/5), 0.5 % at worst on a straight path in still
// water, typically 0.05 to 0.2 %).
//
// Search cost is cut by an A* bound: a node's key is its arrival time plus (distance to the
// disc) / (r + max |v|), which is admissible and consistent (no ground speed exceeds
// r + max |v|), so the answer is the same as plain Dijkstra's.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/flow/flow_field.hpp"
#include "core/target.hpp"

namespace tideplan::test {

struct ReferenceOptions {
  int K = 5;                      // headings: primitive (a, b) with max(|a|, |b|) <= K
  double max_leg_m = 50;          // legs of an edge at most this long (current sampled per leg)
  double obstacle_step_m = 20;    // obstacle samples at most this far apart along a leg
  int time_iterations = 1;        // re-evaluations of a leg's current at its mid-time
  double max_step_time_s = 120;   // a leg slower than this is integrated in time steps of it
  double wait_step_s = 600;       // waiting where |v| < r, in steps of this; 0 = never wait
  // Drifting where |v| >= r: a node may be settled again by an arrival at least this much
  // later than its last one, and edges from it are also tried at the slowest speed; 0 = never.
  double drift_step_s = 600;
  double max_time_s = 86400;      // horizon: no arrival later than t0 + max_time_s
  bool flags_either_layer = true;   // flags only: an obstacle in either bracketing layer counts
  // The current between nodes: bilinear over the water corners only, renormalised (true), or
  // over all four, taking whatever the flow file holds at obstacle nodes (false; for tests).
  bool water_only_currents = true;
  bool lower_bound_pruning = true;  // A* key (exact); false = plain Dijkstra
  // Graph nodes this many per cell of the flow grid (1: the flow's own nodes). The field at
  // the extra nodes is the bilinear interpolant of the flow's nodes - their currents and
  // clearances, obstacle nodes' currents included, as the solver reads the file - so the
  // problem is the same and only the paths get finer: next to a bank, where the current is
  // weakest at the water's edge, paths through the flow's own nodes keep up to half a cell off
  // it and came out 2 % long on the Sado job (0.5 % at refine = 2).
  int refine = 1;
  // Straight edges from every node within reach of the disc (K cells and the radius) to this
  // many points evenly round its edge: the last leg's direction is not limited to the
  // stencil's, which in a cross current as strong as the vehicle cost up to 6 % on paths of
  // a few hundred metres. 0 = none.
  int disc_edge_points = 256;
  // The path found, polished: its vertices (the nodes passed, one at least every
  // polish_spacing_m, and the entry point on the disc's edge) moved by coordinate descent in
  // steps of polish_spacing_m / 2, / 4, ... (polish_levels halvings), a move kept when the
  // vehicle reaches the next vertex sooner, every edge timed and checked by edge() as the
  // search's are but in legs of at most polish_leg_m sampled for obstacles every
  // polish_obstacle_step_m. The graph's headings are a fixed set; where the current is
  // comparable to r the ground track bends, and the straight edges between nodes came out 0.5
  // to 3 % long on the Sado job (8 % once). The polished path is still a feasible path, so its
  // time is still an upper bound; it replaces the search's when shorter. Its legs are finer
  // because an optimiser finds the discretisation's errors: with the search's 50 m legs and
  // 20 m samples the polished paths, re-timed in 5 m legs sampled every metre, came out up to
  // 0.6 % longer or touched land; with 10 m and 2 m, within 0.04 %. A path that waits keeps
  // its waits as holds at their vertices (checked, shortened where that is sooner); a piece the
  // search drifted along is timed drifting. Re-timed, a path may come a little sooner to an
  // edge that the current then blocks: the vehicle may then leave later (holding station, or
  // coming along the edge before more slowly), go straight to the disc's facing side from one
  // of the last vertices, or bend the edge; a sweep that leaves the path infeasible (where the
  // current is as strong as the vehicle, sooner is not always better) is undone. 0 = off.
  int polish_levels = 0;
  double polish_spacing_m = 50;
  double polish_leg_m = 10;
  double polish_obstacle_step_m = 2;
  bool keep_path = false;           // fill LeastTimeResult::path
};

struct LeastTimeQuery {
  double t0 = 0;        // departure time (same time scale as FlowField::times)
  double x = 0, y = 0;  // source (projected metres)
  // Latest arrival (absolute time, e.g. a value function's horizon_end); the search also
  // stops at t0 + ReferenceOptions::max_time_s, whichever comes first.
  double deadline = std::numeric_limits<double>::infinity();
};

struct PathPoint {
  double t, x_m, y_m;  // a wait shows as two points at one place
  bool drifts = false;  // the way on to the next point is the slow one (drifting, see above)
};

struct LeastTimeResult {
  double seconds = std::numeric_limits<double>::infinity();  // +inf: unreachable by the horizon
  long settled = 0;  // nodes settled by the search (a cost measure; drift may settle one again)
  long edges = 0;    // edges evaluated
  long waits = 0;    // wait steps taken by the search (not only on the path)
  // Largest |v| / r met along the path found (legs and waits); >= 1: the path crossed a
  // current the vehicle cannot stem, where the FIFO assumption may fail (see above).
  double max_current_ratio = 0;
  bool waited = false;  // the path waits somewhere
  double graph_seconds = std::numeric_limits<double>::infinity();  // the search's time, before polishing
  // With ReferenceOptions::keep_path: source, the nodes passed, the entry point on the disc.
  std::vector<PathPoint> path;
};

namespace detail {
struct ReferenceCell {  // bilinear interpolation: four node indices and their weights
  std::size_t p00, p10, p01, p11;
  double w00, w10, w01, w11;
};
}  // namespace detail

class ReferenceLeastTime {
 public:
  // Keeps a reference to `flow` (which must outlive this object).
  ReferenceLeastTime(const FlowField& flow, const TargetDisc& target, double speed_mps,
                     const ReferenceOptions& options = {});

  // Least time from (t0, x, y) to the disc's edge, s; +inf when unreachable by the horizon
  // (or when the source is in an obstacle or off the grid).
  LeastTimeResult solve(const LeastTimeQuery& q) const;
  double least_time(double t0, double x, double y) const { return solve({t0, x, y}).seconds; }
  // Many queries, in parallel over the queries (OpenMP, dynamic schedule).
  std::vector<LeastTimeResult> solve_all(const std::vector<LeastTimeQuery>& queries) const;
  std::vector<double> least_times(const std::vector<LeastTimeQuery>& queries) const;

  int headings() const { return static_cast<int>(dirs_.size()); }
  double max_current_mps() const { return vmax_; }
  double speed_mps() const { return r_; }
  const ReferenceOptions& options() const { return opt_; }

 private:
  struct Direction {
    int a, b;              // node offset
    double ux, uy;         // unit vector (metres)
    double length_m;
    int legs;              // legs of length length_m / legs
    int samples_per_leg;   // obstacle samples per leg (at m / samples_per_leg, m = 1..)
  };
  enum class Blocked { none, current, obstacle, tidal_obstacle };
  struct EdgeOutcome {
    bool feasible = false;
    Blocked blocked = Blocked::none;  // why not feasible (tidal: at a node that floods later)
    double reopen_delay = 0;          // tidal: how much later that obstacle may be water
    double arrival = 0;  // at the end point
    bool hits_target = false;
    double target_arrival = 0, entry_x = 0, entry_y = 0;
    double max_ratio = 0;  // largest |v| / r on the legs
  };
  // Straight edge from continuous node coordinates (fi0, fj0) to (fi1, fj1), leaving at t.
  // slow: the slower of the two headings that keep the track (drifting; see drift_step_s).
  EdgeOutcome edge(double fi0, double fj0, double fi1, double fj1, double ux, double uy, double length_m,
                   int legs, int samples_per_leg, double t, bool slow) const;
  void current(double fi, double fj, double t, double& vx, double& vy) const;
  using Cell = detail::ReferenceCell;
  // Bilinear current of layer k over the cell's water corners; false when it has none.
  bool layer_current(std::size_t k, const Cell& c, double& vx, double& vy) const;
  // For a point in an obstacle at time ts: the earliest time it may be water again (a later
  // forecast layer where a node that matters is water); +inf when never.
  double reopening(double fi, double fj, double ts) const;
  // Largest current an edge from node p can meet between t_a and t_b (t_b may be +inf).
  double local_max_current(std::size_t p, double t_a, double t_b) const;
  bool ground_speed(double fi, double fj, double t, double ux, double uy, bool slow, double& s, double& max_ratio) const;
  // Time to cover dist_m along a leg whose current is taken at (fi, fj), leaving at t;
  // `guess` (> 0): a first estimate of it.
  bool leg_time(double fi, double fj, double t, double ux, double uy, bool slow, double dist_m, double guess,
                double& tau, double& max_ratio) const;
  bool in_water(double fi, double fj, double t) const;
  // The vehicle can hold station at node p (|v| < r, in water) throughout [t0, t1].
  bool can_hold(std::size_t p, double t0, double t1) const;
  bool can_hold_at(double fi, double fj, double t0, double t1) const;  // anywhere, node coordinates
  // True when the node box [i0, i1] x [j0, j1] holds no obstacle in any layer that times in
  // [t_from, t_to] bracket.
  bool box_clear(int i0, int j0, int i1, int j1, double t_from, double t_to) const;
  struct Bracket {
    std::size_t k0, k1;
    double w1;
  };
  Bracket bracket(double t) const;
  double heuristic(double fi, double fj) const;
  bool segment_meets_disc(double fi0, double fj0, double fi1, double fj1) const;
  // Straight edge between continuous node coordinates at full speed (slow: the slower way of
  // drifting), in legs of at most leg_m sampled for obstacles every obstacle_step_m; to_disc:
  // aimed a little past (fi1, fj1), on the disc's edge, so that its last leg enters the disc there.
  EdgeOutcome straight_edge(double fi0, double fj0, double fi1, double fj1, double t, bool to_disc, double leg_m,
                            double obstacle_step_m, bool slow = false) const;
  // Polishes `path` (source, vertices, entry point; times filled) leaving at t0, each piece the
  // way (full speed or drifting) the search took it; returns the arrival time of the best path
  // met (+inf when the path as given is not feasible).
  double polish(std::vector<PathPoint>& path, double t0) const;

  FlowField refined_;  // the graph's own field when refine > 1
  const FlowField& flow_;
  TargetDisc target_;
  double r_;
  ReferenceOptions opt_;
  std::vector<Direction> dirs_;
  double vmax_ = 0;
  bool has_clearance_ = false;
  double uniform_step_ = 0, inv_step_ = 0;  // forecast time step when the times are evenly spaced
  std::vector<std::uint8_t> water_;       // [time][y][x]: clearance > 0, or no obstacle flag
  std::vector<std::uint8_t> intertidal_;  // [y][x]: water in some layer, obstacle in another
  std::vector<std::uint8_t> strong_;      // [y][x]: |v| >= r at some time
  std::vector<float> box_max_;            // [time][y][x]: largest |v| at the water nodes within K
  // Per forecast layer, a summed-area table of obstacle nodes ((nx+1) x (ny+1)).
  std::vector<std::vector<std::int32_t>> blocked_sat_;
};

}  // namespace tideplan::test
