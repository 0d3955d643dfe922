#pragma once
// The semi-Lagrangian dynamic-programming step of one node, the method's local update:
//   V(t, x) = min over headings e of [ c dt + V(t + dt, foot(x, e)) ],
// c the running cost per second of the step's speed (1: V is a time; core/running_cost.hpp),
// with the foot point from a midpoint (RK2) step of dx/ds = v(s, x) + r e, V(t + dt, .)
// interpolated (bilinear, bicubic in open water, over a cut cell's water polygon with the shore
// points' own values next to land, core/solver/shore_points.hpp), and the exact time of
// arrival where a step enters the target. Obstacles are their true boundary, the zero of the
// water clearance (core/flow/water_clearance.hpp), not node sets.
//
// Two back ends use it: the backward march of the time-dependent problem
// (semi_lagrangian_solver.cpp) and the Gauss-Seidel sweeps of the steady one
// (steady_semi_lagrangian.cpp). A target's value g(arrival) enters here (value_on_target), and
// the running cost (a Step per candidate speed, update_node_choosing_speed); a discrete state
// (the travel depth, depth_solver.cpp) couples several marches between steps, and another march
// (distributed, another time stepping) reuses it unchanged (docs/architecture.md).
// A header so that the update inlines into each back end's loop: it runs some 10^8 times a solve.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

#include "core/flow/water_clearance.hpp"
#include "core/grid/plane_grid.hpp"
#include "core/plane_length.hpp"
#include "core/solver/shore_fit.hpp"
#include "core/solver/shore_points.hpp"
#include "core/solver/value_solver.hpp"
#include "core/target.hpp"

namespace tideplan::semi_lagrangian {

constexpr float kInvalid = std::numeric_limits<float>::infinity();
constexpr int kCoarseHeadings = 16;
// What nodes inside the target disc hold in the working layers: V is 0 there (g(t) for a
// disc with a value, published as such), and the negative mark tells interpolation that this cell touches the disc, where V(t + dt) is
// taken from the local arrival time instead (its kink at the disc's edge is not bilinear).
constexpr float kInTarget = -1.0f;

// What one backward step from t + dt to t reads.
struct Step {
  const PlaneGrid& g;
  const float* later;  // V(t + dt, .) capped at the time left; +inf on obstacles, kInTarget in the disc
  const float* u0;     // current at t
  const float* v0;
  const float* uh;  // current at t + dt/2
  const float* vh;
  const float* clearance_now;    // water clearance at t (legs of the step)
  const float* clearance_later;  // at t + dt (foot points)
  const std::uint8_t* near_obstacle;
  const std::uint8_t* may_reach;  // a reachable node lies within one step
  double dt, r;
  double vmax;  // strongest current anywhere: how far a step can carry the vehicle
  TargetDisc target;
  double disc_zone_m2;    // (radius + 3/4 cell)^2: where V(t + dt) is the local arrival time
  double inv_dx, inv_dy;  // multiplications instead of divisions in the hot loop
  double cap;             // time left until the horizon (+inf with hold_last)
  double tolerance;       // values within this of `cap` mean "not reachable in time"
  int step = 0;           // index of the step, to stagger periodic work over the grid
  // Bicubic values for the chosen step. Not in the steady sweeps: there values only ever
  // decrease, so a cubic's undershoot would stay and spread instead of being marched away.
  bool cubic = true;
  // The value on the disc at an arrival time (nullptr: 0), and the time t of this step.
  const TargetValue* target_value = nullptr;
  double t = 0;
  // V(t + dt) at the shoreline's crossings of the grid edges (core/solver/shore_points.hpp),
  // +inf where an edge does not cross; nullptr: cells the shore cuts are fitted (shore_fit).
  const float* edge_later = nullptr;
  // The cost per second of this step's speed r, and of the top speed, which prices the time
  // left: `cap` is top_rate times it (1 and 1: V a time). A step slower than the top whose foot
  // point cannot make the horizon (V(t + dt) at later_cap) is no step, or the cap would sink
  // by the difference of the rates at every step and the unreachable look reachable.
  double cost_rate = 1, top_rate = 1;
  double later_cap = std::numeric_limits<double>::infinity();
  // Within this (squared) distance of the disc's centre, a foot point in a cell whose corners
  // span V's cliff is valued no lower than the best corner it can reach (cliff_value); 0: none.
  double cliff_zone_m2 = 0;
};

// The value on the disc when arriving at time `arrival`. V is a time to go and never negative
// (the negative mark kInTarget tells the disc's nodes apart), so a negative g counts as 0.
inline double value_on_target(const Step& s, UtcSeconds arrival) {
  return s.target_value ? std::max(0.0, (*s.target_value)(arrival)) : 0.0;
}

inline double disc_zone_m2(const PlaneGrid& g, const TargetDisc& d) {
  const double reach = d.radius_m + 0.75 * std::max(g.dx_m, g.dy_m);
  return reach * reach;
}

// One update's point (a node, or a shore point on an edge): where it is, the current there at
// t and at t + dt/2, and which checks its steps need.
struct Node {
  std::size_t p;  // the node, or a shore point's water end (for may_reach)
  double x, y;
  double u, v;    // current at t
  double wx, wy;  // current at t + dt/2
  bool check_legs;   // land lies within a step: legs must stay in water
  bool near_target;  // the disc lies within a step: a step may end in it
  bool shore_point = false;  // on the shoreline, not a node: no neighbours, steps may bend
};

// A heading as a unit vector: rotations by fixed angles need no trigonometry.
struct Heading {
  double ex, ey;
  Heading rotated(double c, double s) const { return {c * ex - s * ey, s * ex + c * ey}; }
  // Rotation by a small angle a (|a| <= 0.3): Taylor series to 1e-7, then renormalised.
  Heading rotated_small(double a) const {
    const double a2 = a * a;
    const double c = 1 - a2 / 2 + a2 * a2 / 24, s = a * (1 - a2 / 6 + a2 * a2 / 120);
    Heading h = rotated(c, s);
    const double inv = 1 / std::sqrt(h.ex * h.ex + h.ey * h.ey);
    return {h.ex * inv, h.ey * inv};
  }
};

inline bool bilinear_cell(const Step& s, double x, double y, std::size_t& p, double& a,
                          double& b) {
  const PlaneGrid& g = s.g;
  const double fi = (x - g.x0_m) * s.inv_dx, fj = (y - g.y0_m) * s.inv_dy;
  if (!(fi >= 0 && fj >= 0 && fi <= g.nx - 1 && fj <= g.ny - 1)) return false;
  const int i0 = std::min(static_cast<int>(fi), g.nx - 2);
  const int j0 = std::min(static_cast<int>(fj), g.ny - 2);
  a = fi - i0;
  b = fj - j0;
  p = g.index(i0, j0);
  return true;
}

inline bool sample_pair(const Step& s, const float* fu, const float* fv, double x, double y, double& u, double& v) {
  std::size_t p;
  double a, b;
  if (!bilinear_cell(s, x, y, p, a, b)) return false;
  const std::size_t n = s.g.nx;
  const double w00 = (1 - a) * (1 - b), w10 = a * (1 - b), w01 = (1 - a) * b, w11 = a * b;
  u = w00 * fu[p] + w10 * fu[p + 1] + w01 * fu[p + n] + w11 * fu[p + n + 1];
  v = w00 * fv[p] + w10 * fv[p + 1] + w01 * fv[p + n] + w11 * fv[p + n + 1];
  return true;
}

// A field's bilinear value and gradient in the cell with lower-left node p, at fractions (a, b).
struct Sloped {
  double value, dx, dy;
};
inline Sloped bilinear_sloped(const Step& s, const float* f, std::size_t p, double a, double b) {
  const std::size_t n = s.g.nx;
  const double w00 = (1 - a) * (1 - b), w10 = a * (1 - b), w01 = (1 - a) * b, w11 = a * b;
  return {w00 * f[p] + w10 * f[p + 1] + w01 * f[p + n] + w11 * f[p + n + 1],
          ((1 - b) * (f[p + 1] - f[p]) + b * (f[p + n + 1] - f[p + n])) * s.inv_dx,
          ((1 - a) * (f[p + n] - f[p]) + a * (f[p + n + 1] - f[p + 1])) * s.inv_dy};
}

// Whether the leg from (x0, y0) at t + tau0 dt to (x1, y1) at t + tau1 dt stays in water at
// the times the vehicle passes.
inline bool leg_wet(const Step& s, double x0, double y0, double tau0, double x1, double y1, double tau1) {
  return leg_in_water_in_time(s.g, s.clearance_now, s.clearance_later, x0, y0, tau0, x1, y1, tau1);
}

// The current at t + dt/2 (the midpoint's).
inline bool sample_current(const Step& s, double x, double y, double& u, double& v) {
  return sample_pair(s, s.uh, s.vh, x, y, u, v);
}

// The current at (x, y), `after_s` seconds after the step's time t: linear through the step's
// fields at t and t + dt/2, beyond them too (to t + dt and a few minutes on: a tidal current
// bends little within a step or two, and the field at t + dt/2 alone was 100 to 300 s off).
inline bool current_after(const Step& s, double x, double y, double after_s, double& u, double& v) {
  if (!sample_pair(s, s.uh, s.vh, x, y, u, v)) return false;
  double u0, v0;
  if (!(s.dt > 0) || !sample_pair(s, s.u0, s.v0, x, y, u0, v0)) return true;
  const double w = std::min(after_s / (0.5 * s.dt), 3.0);
  u = u0 + w * (u - u0), v = v0 + w * (v - v0);
  return true;
}

// The time to reach the disc from (x, y), leaving `after_s` seconds after the step's time, on
// the best straight course for a uniform current, taken at the middle of the way in space and
// time rather than at its start (u, v: the current at the start): next to the target the
// current may change by a third over the last cells, where a short path spends most of its
// time, and the start's current alone made V up to 9 % short there. Two passes: each places
// the way's middle with the previous estimate.
inline double arrival_time_local(const Step& s, double x, double y, double u, double v, double after_s) {
  const double tx = s.target.x_m - x, ty = s.target.y_m - y;
  double T = arrival_time_uniform(tx, ty, u, v, s.r, s.target.radius_m);
  for (int pass = 0; pass < 2 && std::isfinite(T) && T > 0; ++pass) {
    // The entry point: the disc is within r T of the drift point (x, y) + w T.
    const double ax = x + u * T, ay = y + v * T;
    const double toward = length(s.target.x_m - ax, s.target.y_m - ay);
    const double f = toward > 0 ? std::min(1.0, s.r * T / toward) : 0;
    const double ex = ax + f * (s.target.x_m - ax), ey = ay + f * (s.target.y_m - ay);
    double um, vm;
    if (!current_after(s, 0.5 * (x + ex), 0.5 * (y + ey), after_s + 0.5 * T, um, vm)) break;
    // A way whose middle the vehicle cannot cross straight is no straight way.
    T = arrival_time_uniform(tx, ty, um, vm, s.r, s.target.radius_m);
    u = um, v = vm;
  }
  return T;
}

// V(t + dt) at a water point of a cell that the shoreline crosses: linear over the cell's water
// polygon with the shore points' own values (core/solver/shore_points.hpp), or, without them
// (the steady sweeps), fitted to the water nodes around (core/solver/shore_fit.hpp).
inline float shore_value(const Step& s, std::size_t p, double x, double y) {
  const PlaneGrid& g = s.g;
  if (s.edge_later) {
    const double v = cut_cell_value(
        g, s.clearance_later, static_cast<int>(p % g.nx), static_cast<int>(p / g.nx), x, y,
        [&](std::size_t q, double& out) {
          out = s.later[q];
          return out < kInvalid && out >= 0;
        },
        [&](std::size_t e, double& out) {
          out = s.edge_later[e];
          return out < kInvalid && out >= 0;
        });
    return std::isnan(v) ? kInvalid : static_cast<float>(v);
  }
  const double v = shore_fit(g, static_cast<int>(p % g.nx), static_cast<int>(p / g.nx), x, y,
                             [&](int i, int j, double& out) {
                               out = s.later[g.index(i, j)];
                               return out < kInvalid && out >= 0;
                             });
  return std::isnan(v) ? kInvalid : static_cast<float>(v);  // NaN: a channel narrower than a cell
}

// V(t + dt) at a foot point whose cell spans V's cliff next to the disc (its corners further
// apart than two cell diagonals at the vehicle's speed: more than any path across the cell can
// take where the vehicle can stem the current). Bilinear, the near side's values leak into the
// far side and promise what no path keeps: at Sado's (149, 32), 0.7 m/s, +9h, V came out 2.8 %
// below both references at 100 m and 12.7 % below at 50 m. A corner the vehicle can reach in a
// straight line, in the foot point's current, bounds V there by its value plus the way to it
// (the corner's value a little later, the time it takes, is not known to the step, so this is
// a guide, not a bound); a corner the current keeps it from lends nothing. The foot point takes
// the larger of the bilinear value and that bound: the cliff's near side keeps its values
// (the flown approaches, core/solver/target_approach.hpp, lower those that are too high), the
// far side no longer borrows them.
inline float cliff_value(const Step& s, std::size_t p, const float* c, double bilinear, double x, double y) {
  const float hi = std::max(std::max(c[0], c[1]), std::max(c[2], c[3]));
  const float lo = std::min(std::min(c[0], c[1]), std::min(c[2], c[3]));
  double u, v;
  if (!(hi - lo > 2 * s.cost_rate * std::hypot(s.g.dx_m, s.g.dy_m) / s.r) || !sample_current(s, x, y, u, v))
    return static_cast<float>(bilinear);
  const int i0 = static_cast<int>(p % s.g.nx), j0 = static_cast<int>(p / s.g.nx);
  double reachable = kInvalid;
  for (int k = 0; k < 4; ++k) {
    const double dx = s.g.x(i0 + (k & 1)) - x, dy = s.g.y(j0 + (k >> 1)) - y, d = std::hypot(dx, dy);
    if (d < 1e-9) {
      reachable = std::min(reachable, double(c[k]));
      continue;
    }
    // Ground speed holding the course to the corner: d.v + sqrt(r^2 - (d x v)^2).
    const double along = (u * dx + v * dy) / d, across = (u * dy - v * dx) / d;
    const double root = s.r * s.r - across * across;
    if (root < 0) continue;
    const double ground = along + std::sqrt(root);
    if (ground > 1e-6) reachable = std::min(reachable, c[k] + s.cost_rate * d / ground);
  }
  return static_cast<float>(std::max(bilinear, reachable));
}

// V(t + dt) at a point (x, y) that is not inside the disc:
// - in a cell that touches the disc, or within 3/4 of a cell of it: the exact arrival time
//   from the point for the current there, since V is a cone there, with its kink at the
//   disc's edge, that no interpolation follows (a disc smaller than a cell may hold no node
//   at all), and the marks inside the disc are no times;
// - four ordinary corners: bilinear (the common case, kept cheap);
// - obstacle corners: the point is in water when its clearance is positive (the true
//   shoreline, not the nodes); V is then fitted to the water nodes around (shore_value),
//   so values of water next to land are not polluted by obstacles.
inline float sample_later(const Step& s, double x, double y) {
  std::size_t p;
  double a, b;
  if (!bilinear_cell(s, x, y, p, a, b)) return kInvalid;
  const std::size_t n = s.g.nx;
  const float c[4] = {s.later[p], s.later[p + 1], s.later[p + n], s.later[p + n + 1]};
  const double w[4] = {(1 - a) * (1 - b), a * (1 - b), (1 - a) * b, a * b};
  const bool water_corners = c[0] + c[1] + c[2] + c[3] < kInvalid;
  auto in_water = [&] {
    const float* cl = s.clearance_later;
    return w[0] * cl[p] + w[1] * cl[p + 1] + w[2] * cl[p + n] + w[3] * cl[p + n + 1] > 0;
  };
  const double tx = s.target.x_m - x, ty = s.target.y_m - y;
  const bool touches_disc = std::min(std::min(c[0], c[1]), std::min(c[2], c[3])) < 0;
  if (touches_disc || tx * tx + ty * ty <= s.disc_zone_m2) {
    double u, v;
    if (!(water_corners || in_water()) || !sample_current(s, x, y, u, v)) return kInvalid;
    const double T = arrival_time_local(s, x, y, u, v, s.dt);
    return static_cast<float>(s.target_value && std::isfinite(T) ? s.cost_rate * T + value_on_target(s, s.t + s.dt + T)
                                                                  : s.cost_rate * T);
  }
  if (water_corners) {
    const double bilinear = w[0] * c[0] + w[1] * c[1] + w[2] * c[2] + w[3] * c[3];
    return tx * tx + ty * ty < s.cliff_zone_m2 ? cliff_value(s, p, c, bilinear, x, y) : static_cast<float>(bilinear);
  }
  if (!in_water()) return kInvalid;
  return shore_value(s, p, x, y);
}

// The cubic through f1 (t = 0) and f2 (t = 1), nodes f0 .. f3 a cell apart, with the slopes at
// f1 and f2 the harmonic means of the chords on either side (Fritsch and Butland's monotone
// piecewise cubic; zero where the chords change sign): it stays within [f1, f2], and a jump in
// the next cell bends it by at most twice its own chord, where Catmull-Rom's central slope
// carries half the jump into the cell.
inline double monotone_cubic(double f0, double f1, double f2, double f3, double t) {
  const double d0 = f1 - f0, d1 = f2 - f1, d2 = f3 - f2;
  const double m1 = d0 * d1 > 0 ? 2 * d0 * d1 / (d0 + d1) : 0;
  const double m2 = d1 * d2 > 0 ? 2 * d1 * d2 / (d1 + d2) : 0;
  const double t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * f1 + (t3 - 2 * t2 + t) * m1 + (-2 * t3 + 3 * t2) * f2 + (t3 - t2) * m2;
}

// V(t + dt) at (x, y) by bicubic interpolation (Catmull-Rom; monotone next to the disc) over the
// 4 x 4 nodes around, where all of them hold ordinary values (no obstacle, no mark of the disc);
// NaN elsewhere.
// Bilinear interpolation errs by h^2/8 times V's curvature at every step, always upwards
// where V is convex, and in narrow channels, where isochrones bend round the banks, that
// sums to percents over a path; the cubic's error is of fourth order. The result is kept
// within the cell's corner values, so the update stays a bounded combination of later values
// (no new extremum, the maximum principle holds).
inline double sample_later_cubic(const Step& s, double x, double y) {
  const PlaneGrid& g = s.g;
  const double fi = (x - g.x0_m) * s.inv_dx, fj = (y - g.y0_m) * s.inv_dy;
  const int i0 = static_cast<int>(std::floor(fi)), j0 = static_cast<int>(std::floor(fj));
  if (i0 < 1 || j0 < 1 || i0 + 2 >= g.nx || j0 + 2 >= g.ny) return std::numeric_limits<double>::quiet_NaN();
  const double a = fi - i0, b = fj - j0;
  auto weights = [](double t, double w[4]) {
    const double t2 = t * t, t3 = t2 * t;
    w[0] = 0.5 * (-t3 + 2 * t2 - t), w[1] = 0.5 * (3 * t3 - 5 * t2 + 2);
    w[2] = 0.5 * (-3 * t3 + 4 * t2 + t), w[3] = 0.5 * (t3 - t2);
  };
  const double tx = s.target.x_m - x, ty = s.target.y_m - y;
  const bool in_cliff_zone = tx * tx + ty * ty < s.cliff_zone_m2;
  double wx[4], wy[4];
  if (!in_cliff_zone) weights(a, wx), weights(b, wy);
  // Next to the disc, monotone in each direction: there V's cliff (a jump of minutes between
  // nodes that can stem the current and nodes that cannot) lies within the 4 x 4 nodes of
  // cells whose own corners differ smoothly, and Catmull-Rom, bounded only by those corners,
  // undershot: on the Sado job at 1.0 m/s, north of the disc at +2h10 .. +3h20, V came out up to
  // 19 % below the steering-law reference (at (146, 34), +3h20, 254.9 s against 299.0 s;
  // 299.0 s with the monotone cubic). Away from the disc V has no cliff and Catmull-Rom's
  // fourth order stays.
  double sum = 0, rows[4];
  float most = 0;
  for (int r = 0; r < 4; ++r) {
    const float* row = s.later + g.index(i0 - 1, j0 - 1 + r);
    const float c0 = row[0], c1 = row[1], c2 = row[2], c3 = row[3];
    const float row_least = std::min(std::min(c0, c1), std::min(c2, c3));
    if (!(row_least >= 0 && c0 + c1 + c2 + c3 < kInvalid)) return std::numeric_limits<double>::quiet_NaN();
    if (in_cliff_zone) {
      most = std::max(most, std::max(std::max(c0, c1), std::max(c2, c3)));  // only the rule below reads it
      rows[r] = monotone_cubic(c0, c1, c2, c3, a);
    } else {
      sum += wy[r] * (wx[0] * c0 + wx[1] * c1 + wx[2] * c2 + wx[3] * c3);
    }
  }
  if (in_cliff_zone) sum = monotone_cubic(rows[0], rows[1], rows[2], rows[3], b);
  // Not next to the disc where the stencil reaches nodes that cannot arrive: in a current
  // stronger than the vehicle the cone of starts that can reach the disc ends there in a jump
  // to the time left, and the cubic undershoots within the cell's corner values beside it (a
  // uniform current 1.3 times the vehicle's speed at 50 m: V 10.6 % below the exact time at the
  // cone's edge, tests/test_target_approach.cpp; measured with Catmull-Rom: with the monotone
  // cubic no Sado sample moves without this rule). Across V's cliff between finite values the
  // cubic stays: without it there the Sado job's V came out up to 12 % long.
  if (in_cliff_zone && !(most < s.later_cap - s.tolerance))
    return std::numeric_limits<double>::quiet_NaN();
  const std::size_t p = g.index(i0, j0), n = g.nx;
  const float lo = std::min(std::min(s.later[p], s.later[p + 1]), std::min(s.later[p + n], s.later[p + n + 1]));
  const float hi = std::max(std::max(s.later[p], s.later[p + 1]), std::max(s.later[p + n], s.later[p + n + 1]));
  return std::clamp(sum, double(lo), double(hi));
}

// Fraction of the straight move (x, y) -> (x + mx, y + my) at which it enters the disc;
// > 1 when it does not.
inline double entry_fraction(const TargetDisc& d, double x, double y, double mx, double my) {
  const double fx = x - d.x_m, fy = y - d.y_m;
  const double c = fx * fx + fy * fy - d.radius_m * d.radius_m;
  if (c <= 0) return 0;
  const double a = mx * mx + my * my, b = fx * mx + fy * my;  // |f + s m|^2 = R^2, half b
  if (b >= 0 || a <= 0) return 2;
  const double disc = b * b - a * c;
  if (disc < 0) return 2;
  return (-b - std::sqrt(disc)) / a;
}

// The cost of holding heading `h` for one step from the node, less dt: V(t + dt) at the
// foot point, or, when the step enters the target disc, its time of entry minus dt (the
// move is straight at the step's midpoint velocity, the midpoint rule's own path);
// +inf when a checked leg crosses an obstacle.
// The midpoint (RK2) step from the node with heading h: its midpoint and its move.
inline bool midpoint_step(const Step& s, const Node& nd, Heading h, double& xm, double& ym, double& mx, double& my) {
  xm = nd.x + 0.5 * s.dt * (nd.u + s.r * h.ex);
  ym = nd.y + 0.5 * s.dt * (nd.v + s.r * h.ey);
  double um, vm;
  if (!sample_current(s, xm, ym, um, vm)) return false;
  mx = s.dt * (um + s.r * h.ex), my = s.dt * (vm + s.r * h.ey);
  return true;
}

// For a step with heading h whose full midpoint move (mx, my) enters the disc at fraction f:
// the entry timed again with the current at the middle of the way to it, at that time
// (current_after), the full step's midpoint lying past the entry,
// often in the disc, where the current differs: V on the Sado grid came out 0.5 to 0.8 % short
// on direct paths of two or three minutes. Two passes; (mx, my) becomes the move at the
// entry's velocity. A pass whose move no longer enters within the step is not taken.
inline double timed_entry(const Step& s, const Node& nd, Heading h, double f, double& mx, double& my) {
  for (int pass = 0; pass < 2 && f > 0; ++pass) {
    const double half = 0.5 * f * s.dt;
    const double xm = nd.x + half * (nd.u + s.r * h.ex), ym = nd.y + half * (nd.v + s.r * h.ey);
    double um, vm;
    if (!current_after(s, xm, ym, half, um, vm)) break;
    const double gx = um + s.r * h.ex, gy = vm + s.r * h.ey;
    const double next = entry_fraction(s.target, nd.x, nd.y, s.dt * gx, s.dt * gy);
    if (next > 1) break;
    f = next, mx = s.dt * gx, my = s.dt * gy;
  }
  return f;
}

inline float value_after_heading(const Step& s, const Node& nd, Heading h) {
  const double x = nd.x, y = nd.y;
  double xm, ym, mx, my;
  if (!midpoint_step(s, nd, h, xm, ym, mx, my)) return kInvalid;
  const double xf = x + mx, yf = y + my;
  if (nd.near_target) {
    double f = entry_fraction(s.target, x, y, mx, my);
    if (f <= 1) {
      f = timed_entry(s, nd, h, f, mx, my);
      if (nd.check_legs && !leg_wet(s, x, y, 0, x + f * mx, y + f * my, f)) return kInvalid;
      return static_cast<float>(s.cost_rate * ((f - 1) * s.dt) + value_on_target(s, s.t + f * s.dt));
    }
  }
  if (nd.check_legs &&
      !(leg_wet(s, x, y, 0, xm, ym, 0.5) && leg_wet(s, xm, ym, 0.5, xf, yf, 1)))
    return kInvalid;
  return sample_later(s, xf, yf);
}

// The cost of heading h as value_after_heading, for a step in open water whose foot point falls
// in an ordinary cell (four corners with values, away from the disc), and the heading that the
// first-order condition points to: the cost is V(F(h)) with F the foot point, whose derivative
// in the heading angle is dt r (I + dt/2 Dw) e_perp (Dw: the current's gradient at the step's
// midpoint), so it is stationary where e is opposite to (I + dt/2 Dw)^T grad V(F). false where
// this does not apply (the full search then decides).
inline bool value_and_descent_after_heading(const Step& s, const Node& nd, Heading h, float& value, Heading& next,
                                            double& xf, double& yf) {
  const double xm = nd.x + 0.5 * s.dt * (nd.u + s.r * h.ex), ym = nd.y + 0.5 * s.dt * (nd.v + s.r * h.ey);
  std::size_t p;
  double a, b;
  if (!bilinear_cell(s, xm, ym, p, a, b)) return false;
  const Sloped u = bilinear_sloped(s, s.uh, p, a, b), v = bilinear_sloped(s, s.vh, p, a, b);
  xf = nd.x + s.dt * (u.value + s.r * h.ex), yf = nd.y + s.dt * (v.value + s.r * h.ey);
  const double tx = s.target.x_m - xf, ty = s.target.y_m - yf;
  if (tx * tx + ty * ty <= s.disc_zone_m2 || !bilinear_cell(s, xf, yf, p, a, b)) return false;
  const std::size_t n = s.g.nx;
  const float c0 = s.later[p], c1 = s.later[p + 1], c2 = s.later[p + n], c3 = s.later[p + n + 1];
  if (!(std::min(std::min(c0, c1), std::min(c2, c3)) >= 0 && c0 + c1 + c2 + c3 < kInvalid)) return false;
  const Sloped V = bilinear_sloped(s, s.later, p, a, b);
  value = static_cast<float>(V.value);
  const double k = 0.5 * s.dt;
  const double dx = V.dx + k * (u.dx * V.dx + v.dx * V.dy), dy = V.dy + k * (u.dy * V.dx + v.dy * V.dy);
  const double norm = std::sqrt(dx * dx + dy * dy);
  if (!(norm > 0)) return false;
  next = {-dx / norm, -dy / norm};
  return true;
}

// A step that turns half-way, heading h1 and then h2, each half a midpoint step in the current
// at t + dt/2: the step of a shore point. A straight step from a point on a convex shore must
// leave it along the tangent (every chord crosses land), which with 350 m steps round a 1 km
// island adds 4 % to the way round it; bending half-way follows the shore four times closer.
inline float value_after_bend(const Step& s, const Node& nd, Heading h1, Heading h2) {
  const double half = 0.5 * s.dt;
  double ua, va, ub, vb, u1, v1;
  const double xa = nd.x + 0.5 * half * (nd.u + s.r * h1.ex), ya = nd.y + 0.5 * half * (nd.v + s.r * h1.ey);
  if (!sample_current(s, xa, ya, ua, va)) return kInvalid;
  const double m1x = half * (ua + s.r * h1.ex), m1y = half * (va + s.r * h1.ey);
  const double x1 = nd.x + m1x, y1 = nd.y + m1y;
  if (!sample_current(s, x1, y1, u1, v1)) return kInvalid;
  const double xb = x1 + 0.5 * half * (u1 + s.r * h2.ex), yb = y1 + 0.5 * half * (v1 + s.r * h2.ey);
  if (!sample_current(s, xb, yb, ub, vb)) return kInvalid;
  const double m2x = half * (ub + s.r * h2.ex), m2y = half * (vb + s.r * h2.ey);
  const double xf = x1 + m2x, yf = y1 + m2y;
  if (nd.near_target) {
    double f = entry_fraction(s.target, nd.x, nd.y, m1x, m1y);
    if (f <= 1) {
      if (nd.check_legs && !leg_wet(s, nd.x, nd.y, 0, nd.x + f * m1x, nd.y + f * m1y, 0.5 * f)) return kInvalid;
      return static_cast<float>(s.cost_rate * ((0.5 * f - 1) * s.dt) + value_on_target(s, s.t + 0.5 * f * s.dt));
    }
    f = entry_fraction(s.target, x1, y1, m2x, m2y);
    if (f <= 1) {
      if (nd.check_legs && !(leg_wet(s, nd.x, nd.y, 0, x1, y1, 0.5) &&
                             leg_wet(s, x1, y1, 0.5, x1 + f * m2x, y1 + f * m2y, 0.5 + 0.5 * f)))
        return kInvalid;
      return static_cast<float>(s.cost_rate * ((0.5 + 0.5 * f - 1) * s.dt) +
                                value_on_target(s, s.t + (0.5 + 0.5 * f) * s.dt));
    }
  }
  if (nd.check_legs &&
      !(leg_wet(s, nd.x, nd.y, 0, x1, y1, 0.5) && leg_wet(s, x1, y1, 0.5, xf, yf, 1)))
    return kInvalid;
  return sample_later(s, xf, yf);
}

// The best bent step of a shore point near heading h (found for straight steps): first headings
// within 0.2 rad of h, each with turns of up to 0.35 rad half-way.
inline float best_bent_step(const Step& s, const Node& nd, Heading h) {
  static const std::array<Heading, 7> turns = [] {
    std::array<Heading, 7> t;
    const double a[7] = {0.0, 0.1, -0.1, 0.2, -0.2, 0.35, -0.35};
    for (int k = 0; k < 7; ++k) t[k] = {std::cos(a[k]), std::sin(a[k])};
    return t;
  }();
  // The 35 bent steps are valued as if their legs were clear, and the legs checked from the
  // best down until one is: the same minimum over the steps in water, for a few leg checks
  // instead of 70 (the checks were half the Sado solve).
  struct Try {
    float value;
    Heading h1, h2;
  };
  std::array<Try, 35> tries;
  Node open = nd;
  open.check_legs = false;
  int m = 0;
  for (int k = 0; k < 5; ++k) {
    const Heading h1 = h.rotated(turns[k].ex, turns[k].ey);
    for (const Heading& turn : turns) {
      const Heading h2 = h1.rotated(turn.ex, turn.ey);
      tries[m++] = {value_after_bend(s, open, h1, h2), h1, h2};
    }
  }
  std::sort(tries.begin(), tries.end(), [](const Try& a, const Try& b) { return a.value < b.value; });
  for (const Try& t : tries) {
    if (!(t.value < kInvalid)) break;
    const float v = value_after_bend(s, nd, t.h1, t.h2);
    if (v < kInvalid) return v;
  }
  return kInvalid;
}

// Direction of steepest descent of V(t + dt) at node p, from central (or one-sided)
// differences over reachable neighbours.
inline bool descent_heading(const Step& s, int i, int j, Heading& h) {
  const PlaneGrid& g = s.g;
  const std::size_t p = g.index(i, j);
  auto diff = [&](std::size_t lo, std::size_t hi, bool has_lo, bool has_hi, double h, double& d) {
    const bool lo_ok = has_lo && s.later[lo] < kInvalid, hi_ok = has_hi && s.later[hi] < kInvalid;
    if (lo_ok && hi_ok) d = (s.later[hi] - s.later[lo]) / (2 * h);
    else if (hi_ok && s.later[p] < kInvalid) d = (s.later[hi] - s.later[p]) / h;
    else if (lo_ok && s.later[p] < kInvalid) d = (s.later[p] - s.later[lo]) / h;
    else return false;
    return true;
  };
  double gx, gy;
  if (!diff(p - 1, p + 1, i > 0, i < g.nx - 1, g.dx_m, gx)) return false;
  if (!diff(p - g.nx, p + g.nx, j > 0, j < g.ny - 1, g.dy_m, gy)) return false;
  const double norm = std::sqrt(gx * gx + gy * gy);
  if (!(norm > 0)) return false;
  h = {-gx / norm, -gy / norm};
  return true;
}

inline const Heading* coarse_headings() {
  static const auto table = [] {
    std::array<Heading, kCoarseHeadings> t;
    for (int k = 0; k < kCoarseHeadings; ++k) {
      const double a = 2 * std::numbers::pi * k / kCoarseHeadings;
      t[k] = {std::cos(a), std::sin(a)};
    }
    return t;
  }();
  return table.data();
}

struct HeadingSearch {
  float value = kInvalid;  // V(t + dt) at the foot point of the best heading
  Heading heading{1, 0};
  bool foot_known = false;  // the foot point of that heading, when the search has it
  double fx = 0, fy = 0;
  bool value_at_heading = true;  // false: `value` is that of a heading within 0.01 rad of it
};

// The heading minimising the cost of a step from the node: the previous step's heading and
// the local descent direction are tried (and 16 headings where `scan`, or where neither is
// known), then a parabola through three headings refines the best.
inline HeadingSearch search_heading(const Step& s, int i, int j, const Node& nd, Heading previous, bool has_previous,
                                   bool scan) {
  // The refinement below explores +-kDelta around the start, so a descent direction within
  // half of that of the previous heading adds nothing. A shore point has no neighbours to take
  // a gradient from.
  constexpr double kDelta = 0.15;
  static const double kNearPrevious = std::cos(0.5 * kDelta);
  Heading descent{1, 0};
  const bool has_descent = !nd.shore_point && descent_heading(s, i, j, descent);
  const bool descent_new = has_descent && !(has_previous && descent.ex * previous.ex + descent.ey * previous.ey > kNearPrevious);
  // Open water, the heading known from the later step and the local descent agreeing with it:
  // follow the first-order condition from it (value_and_descent_after_heading), one or two
  // evaluations instead of the five of the search below, which takes over wherever this does
  // not settle within a few steps of the heading.
  if (has_previous && !descent_new && !scan && !nd.check_legs && !nd.near_target && !nd.shore_point) {
    // The first-order heading from the previous one: within 0.01 rad of it, taken (the cost is
    // flat there: 0.01 rad costs dt r |grad V| 5e-5, about 0.01 s for a 200 s step); within
    // 0.1 rad, one more step of the condition, kept when lower and settled.
    static const double kConverged = std::cos(0.01), kSettled = std::cos(0.1);
    float v0, v1;
    Heading n0, n1;
    double fx, fy;
    if (value_and_descent_after_heading(s, nd, previous, v0, n0, fx, fy)) {
      const double turn = n0.ex * previous.ex + n0.ey * previous.ey;
      // Settled: the condition's heading is the better one, and its value is the cubic's at
      // its foot point (update_point); the previous heading's value stands where no cubic applies.
      if (turn > kConverged) return {v0, n0, false, 0, 0, false};
      if (turn > kSettled && value_and_descent_after_heading(s, nd, n0, v1, n1, fx, fy) && v1 <= v0 &&
          n1.ex * n0.ex + n1.ey * n0.ey > kConverged)
        return {v1, n0, true, fx, fy};
    }
  }
  float g0 = kInvalid;
  Heading h0{1, 0};
  auto value = [&](Heading h) { return value_after_heading(s, nd, h); };
  // A heading that matters only if it beats the best so far has its legs checked only if, clear,
  // it would: a checked value is the clear one or invalid, so the outcome is the same, and a
  // search with leg checks (a winner that crosses land) scans 16 headings mostly worse.
  Node open = nd;
  open.check_legs = false;
  auto consider = [&](Heading h) {
    if (nd.check_legs && !(value_after_heading(s, open, h) < g0)) return;
    const float v = value(h);
    if (v < g0) g0 = v, h0 = h;
  };
  if (has_previous) consider(previous);
  if (descent_new) consider(descent);
  // A node with no heading yet has just come within reach (or is still outside): its
  // neighbourhood mixes reachable values with capped or extended ones, and the local
  // gradient cannot be trusted.
  if (scan || !has_previous || g0 == kInvalid)
    for (int k = 0; k < kCoarseHeadings; ++k) consider(coarse_headings()[k]);
  if (g0 == kInvalid) return {};

  double delta = kDelta;
  for (int level = 0; level < 3; ++level) {
    const double c = std::cos(delta), sn = std::sin(delta);
    float gm = value(h0.rotated(c, -sn));
    float gp = value(h0.rotated(c, sn));
    int slides = 0;
    while ((gm < g0 || gp < g0) && slides < 8) {
      if (gm < gp) {
        gp = g0, g0 = gm, h0 = h0.rotated(c, -sn);
        gm = value(h0.rotated(c, -sn));
      } else {
        gm = g0, g0 = gp, h0 = h0.rotated(c, sn);
        gp = value(h0.rotated(c, sn));
      }
      ++slides;
    }
    double shift = 1;
    const double curvature = double(gm) - 2.0 * g0 + gp;
    if (gm < kInvalid && gp < kInvalid && curvature > 0) {
      shift = std::clamp(0.5 * (double(gm) - gp) / curvature, -1.0, 1.0);
      if (std::fabs(shift) > 1e-3) {
        const Heading h1 = h0.rotated_small(shift * delta);
        const float g1 = value(h1);
        if (g1 < g0) g0 = g1, h0 = h1;
      }
    }
    // The optimum may lie at the edge of the blocked headings (a step that grazes a convex
    // shore, the best way round an island): bisect towards that edge rather than stop a
    // whole delta short of it.
    if ((gm == kInvalid) != (gp == kInvalid)) {
      const double side = gm == kInvalid ? -1.0 : 1.0;
      double open = 0, blocked = delta;
      Heading best = h0;
      for (int b = 0; b < 5; ++b) {
        const double mid = 0.5 * (open + blocked);
        const Heading hm = h0.rotated_small(side * mid);
        const float gmid = value(hm);
        if (gmid < kInvalid) {
          open = mid;
          if (gmid < g0) g0 = gmid, best = hm;
        } else {
          blocked = mid;
        }
      }
      h0 = best;
    }
    // A parabola through headings this close to the optimum leaves an error of order
    // delta^2 times the offset: one level is enough when no sliding was needed.
    if (slides == 0 && std::fabs(shift) <= 0.5) break;
    delta *= 0.25;
  }
  return {g0, h0};
}

// The update of a point in water (node (i, j), or a shore point: Node::shore_point, i and j unused), given
// where it is and the currents there; heading: its optimal heading at the later step (ex = NaN
// when unknown), updated.
inline float update_point(const Step& s, int i, int j, Node nd, bool near_land, float& heading_x, float& heading_y) {
  double best = s.cap;

  // Arrival within this step: the closed form for the point's current held over the step,
  // exact in a uniform current; the heading search below times the entry of each step too.
  const double dcx = s.target.x_m - nd.x, dcy = s.target.y_m - nd.y;
  const double wx = nd.wx, wy = nd.wy;
  const double reach = (s.r + std::sqrt(wx * wx + wy * wy)) * s.dt + s.target.radius_m;
  const double step_reach = (s.r + s.vmax) * s.dt + s.target.radius_m;  // with any current
  nd.near_target = dcx * dcx + dcy * dcy <= step_reach * step_reach;
  if (dcx * dcx + dcy * dcy <= reach * reach) {
    const double T = arrival_time_local(s, nd.x, nd.y, wx, wy, 0.0);
    if (T <= s.dt) {
      const double ax = nd.x + wx * T, ay = nd.y + wy * T;  // drift point; the disc is within r T of it
      const double toward = length(dcx - wx * T, dcy - wy * T);
      const double f = toward > 0 ? s.r * T / toward : 0;
      if (!near_land || leg_wet(s, nd.x, nd.y, 0, ax + f * (s.target.x_m - ax), ay + f * (s.target.y_m - ay), T / s.dt))
        best = std::min(best, s.cost_rate * T + value_on_target(s, s.t + T));
    }
  }

  // Best heading for a full step. Near land, headings are first searched as if the legs
  // were clear, and the winner checked: when it does not cross land it is also the best
  // heading that does not, and the costly leg checks are paid once instead of per heading.
  const bool has_previous = std::isfinite(heading_x);
  const Heading previous{heading_x, heading_y};
  // Where land is near, optimal paths may switch sides of an island: a coarse scan every
  // few steps (staggered over the grid) lets a node find the other side. Next to the target
  // the cost jumps where steps start to enter the disc: scan there too.
  const bool scan = (near_land && (s.step + i + j) % 8 == 0) || nd.near_target || nd.shore_point;
  HeadingSearch found = search_heading(s, i, j, nd, previous, has_previous, scan);
  if (near_land && found.value < kInvalid) {
    Node checked = nd;
    checked.check_legs = true;
    const float v = value_after_heading(s, checked, found.heading);
    if (v == kInvalid) found = search_heading(s, i, j, checked, previous, has_previous, true);
    else if (!found.value_at_heading) found.value = v, found.value_at_heading = true;
  }
  // A shore point: the straight steps' best, then bent ones near it (value_after_bend).
  if (nd.shore_point && found.value < kInvalid) {
    Node checked = nd;
    checked.check_legs = true;
    found.value = std::min(found.value, best_bent_step(s, checked, found.heading));
  }
  if (found.value < kInvalid) {
    // The heading search compares bilinear values (cheap, and the cost is flat at the
    // optimum); the chosen step's own value is then taken from the bicubic, where it applies.
    double value = found.value;
    double xm, ym, mx, my;
    // Not for a step that enters the disc (its value is the entry's), nor next to the disc,
    // where V is a cone whose curvature the cubic undershoots.
    if (found.foot_known) {
      xm = ym = 0, mx = found.fx - nd.x, my = found.fy - nd.y;
    }
    if (s.cubic && !nd.shore_point && (found.foot_known || midpoint_step(s, nd, found.heading, xm, ym, mx, my)) &&
        !(nd.near_target && entry_fraction(s.target, nd.x, nd.y, mx, my) < 1)) {
      const double fx = nd.x + mx, fy = nd.y + my;
      const double near_disc = s.target.radius_m + 3 * std::max(s.g.dx_m, s.g.dy_m);
      if ((fx - s.target.x_m) * (fx - s.target.x_m) + (fy - s.target.y_m) * (fy - s.target.y_m) > near_disc * near_disc) {
        const double cubic = sample_later_cubic(s, fx, fy);
        if (!std::isnan(cubic)) value = cubic, found.value_at_heading = true;
      }
    }
    // In open water (near land the check above has valued the heading itself).
    if (!found.value_at_heading) value = value_after_heading(s, nd, found.heading);
    if (!(s.cost_rate < s.top_rate && !(value < s.later_cap - s.tolerance))) best = std::min(best, s.cost_rate * s.dt + value);
    heading_x = best < s.cap - s.tolerance ? static_cast<float>(found.heading.ex)
                                           : std::numeric_limits<float>::quiet_NaN();
    heading_y = static_cast<float>(found.heading.ey);
  }
  return static_cast<float>(best);
}

// heading: this node's optimal heading at the later step (ex = NaN when unknown), updated.
inline float update_node(const Step& s, int i, int j, float& heading_x, float& heading_y) {
  const std::size_t p = s.g.index(i, j);
  if (!(s.clearance_now[p] > 0)) return kInvalid;
  // Waiting out the horizon "costs" the time left: V is capped there, which keeps it
  // continuous across the edge of the reachable set (an infinite value would make that
  // edge stall where it meets the grid's staircase).
  if (!s.may_reach[p]) {
    heading_x = std::numeric_limits<float>::quiet_NaN();
    return static_cast<float>(s.cap);
  }
  const Node nd{p, s.g.x(i), s.g.y(j), s.u0[p], s.v0[p], s.uh[p], s.vh[p], false, false};
  return update_point(s, i, j, nd, s.near_obstacle[p], heading_x, heading_y);
}

// The vehicle choosing its speed as well as its heading: steps[0 .. count) one per candidate
// speed (ascending, each with its cost rate), the cheapest wins. The choice moves little from one
// step to the next, so from the point's choice at the later step (`speed`, updated;
// kSpeedUnknown when none) only neighbours are tried while they are cheaper; all of them where
// `scan` or none is known. `update(step, heading_x, heading_y)` is the point's update at one speed.
constexpr std::uint8_t kSpeedUnknown = 255;
constexpr int kMaxSpeeds = 32;
template <class Update>
inline float cheapest_speed(const Step* steps, int count, std::uint8_t& speed, bool scan, float& heading_x,
                            float& heading_y, Update update) {
  std::array<float, kMaxSpeeds> value{}, hx{}, hy{};
  std::array<bool, kMaxSpeeds> done{};
  auto at = [&](int k) {
    if (!done[k]) {
      hx[k] = heading_x, hy[k] = heading_y;
      value[k] = update(steps[k], hx[k], hy[k]);
      done[k] = true;
    }
    return value[k];
  };
  auto arrives = [&](int k) { return at(k) < steps[k].cap - steps[k].tolerance; };  // by the horizon
  int best = count - 1;
  if (scan || speed >= count) {
    // The top speed first: where it cannot arrive by the horizon no slower speed can (a vehicle
    // that may go at s_max may go slower), and the others are not tried.
    if (arrives(best))
      for (int k = count - 2; k >= 0; --k)
        if (at(k) < at(best)) best = k;
  } else {
    best = speed;
    while (best + 1 < count && at(best + 1) < at(best)) ++best;
    if (best == speed)
      while (best > 0 && at(best - 1) < at(best)) --best;
  }
  heading_x = hx[best], heading_y = hy[best];
  speed = arrives(best) ? static_cast<std::uint8_t>(best) : kSpeedUnknown;
  return value[best];
}

inline float update_node_choosing_speed(const Step* steps, int count, int i, int j, float& heading_x, float& heading_y,
                                        std::uint8_t& speed, bool scan) {
  const Step& s = steps[count - 1];
  const std::size_t p = s.g.index(i, j);
  if (!(s.clearance_now[p] > 0)) return kInvalid;
  if (!s.may_reach[p]) {  // as update_node: the cap, the top speed's cost of the time left
    heading_x = std::numeric_limits<float>::quiet_NaN();
    speed = kSpeedUnknown;
    return static_cast<float>(s.cap);
  }
  const Node nd{p, s.g.x(i), s.g.y(j), s.u0[p], s.v0[p], s.uh[p], s.vh[p], false, false};
  auto update = [&](const Step& sk, float& hx, float& hy) { return update_point(sk, i, j, nd, s.near_obstacle[p], hx, hy); };
  if (!scan && speed < count && std::isfinite(heading_x)) {
    // The neighbours probed first, each with one step along the node's heading at the later
    // step (the cost is flat in the heading at its optimum, and alike for neighbouring speeds):
    // the full update (heading search, cubic value) only for the cheapest probe. A third of the
    // cost of updating every neighbour.
    Node probe_node = nd;
    probe_node.near_target = true;  // a probe's step may enter the disc: timed as such
    const Heading h{heading_x, heading_y};
    auto probe = [&](int k) {
      const Step& sk = steps[k];
      const float v = value_after_heading(sk, probe_node, h);
      return sk.cost_rate < sk.top_rate && !(v < sk.later_cap - sk.tolerance) ? kInvalid
                                                                             : static_cast<float>(sk.cost_rate * sk.dt + v);
    };
    int best = speed;
    float at_best = probe(best);
    for (int dir : {1, -1}) {
      const int from = best;
      for (int k = best + dir; k >= 0 && k < count; k += dir) {
        const float v = probe(k);
        if (!(v < at_best)) break;
        best = k, at_best = v;
      }
      if (best != from) break;
    }
    if (at_best < kInvalid) {
      float hx = heading_x, hy = heading_y;
      float v = update(steps[best], hx, hy);
      // The top speed in full too: a probe along another speed's heading can miss the top
      // speed's way (a crab angle in a cross current), and E would then exceed what the
      // full-speed path costs, c(s_max) V: at 0.5 % of Sado's node-departures, by up to 7 %,
      // without this, and as many when it is skipped where the top speed's probe is 1 % dearer.
      if (best != count - 1) {
        float tx = heading_x, ty = heading_y;
        const float vt = update(steps[count - 1], tx, ty);
        if (vt < v) v = vt, hx = tx, hy = ty, best = count - 1;
      }
      if (v < s.cap - s.tolerance) {
        heading_x = hx, heading_y = hy, speed = static_cast<std::uint8_t>(best);
        return v;
      }
    }
  }
  return cheapest_speed(steps, count, speed, true, heading_x, heading_y, update);
}

// The update of the shore point on edge e at time t (core/solver/shore_points.hpp); +inf when
// the edge does not cross the shoreline now. The point is taken a thousandth of a cell into the
// water, where the clearance is positive and its legs can start.
inline float update_shore_point(const Step& s, std::size_t e) {
  double x, y;
  if (!edge_crossing(s.g, s.clearance_now, e, x, y)) return kInvalid;
  const std::size_t p = water_end(s.g, s.clearance_now, e);
  const double px = s.g.x(static_cast<int>(p % s.g.nx)), py = s.g.y(static_cast<int>(p / s.g.nx));
  const double len = length(px - x, py - y), nudge = 1e-3 * std::min(s.g.dx_m, s.g.dy_m);
  if (len > nudge) x += nudge * (px - x) / len, y += nudge * (py - y) / len;
  if (!(clearance_at_point(s.g, s.clearance_now, x, y) > 0)) return kInvalid;
  if (!s.may_reach[p]) return static_cast<float>(s.cap);
  Node nd{p, x, y, 0, 0, 0, 0, false, false, true};
  if (!sample_pair(s, s.u0, s.v0, x, y, nd.u, nd.v) || !sample_current(s, x, y, nd.wx, nd.wy)) return kInvalid;
  float hx = std::numeric_limits<float>::quiet_NaN(), hy = 0;
  return update_point(s, -1, -1, nd, true, hx, hy);
}

inline float update_shore_point_choosing_speed(const Step* steps, int count, std::size_t e, std::uint8_t& speed,
                                              bool scan) {
  float hx = std::numeric_limits<float>::quiet_NaN(), hy = 0;  // a shore point keeps no heading
  return cheapest_speed(steps, count, speed, scan, hx, hy,
                        [&](const Step& sk, float&, float&) { return update_shore_point(sk, e); });
}

}  // namespace tideplan::semi_lagrangian
