#pragma once
// The water clearance: a signed distance (m) to the boundary of the obstacles, > 0 in water,
// held at the nodes of a PlaneGrid. Interpolated bilinearly, its zero level is the shoreline
// at sub-cell resolution, so a channel keeps its width however the grid falls on it, and a
// foot point or a leg between two water nodes can still be found to touch land.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/grid/plane_grid.hpp"
#include "core/plane_length.hpp"

namespace tideplan {

// Bilinear clearance at (x, y) of the node clearances node(p); a point off the grid is in an
// obstacle (returns -1). Inline: leg checks call it some 10^8 times a solve and 10^7 times a
// gain map.
template <class NodeClearance>
double bilinear_clearance(const PlaneGrid& g, const NodeClearance& node, double x, double y) {
  const double fi = g.fi(x), fj = g.fj(y);
  if (!(fi >= 0 && fj >= 0 && fi <= g.nx - 1 && fj <= g.ny - 1)) return -1;
  const int i0 = std::min(static_cast<int>(fi), g.nx - 2), j0 = std::min(static_cast<int>(fj), g.ny - 2);
  const double a = fi - i0, b = fj - j0;
  const std::size_t p = g.index(i0, j0), n = g.nx;
  return (1 - b) * ((1 - a) * node(p) + a * node(p + 1)) + b * ((1 - a) * node(p + n) + a * node(p + n + 1));
}

// Of one layer of node clearances.
inline double clearance_at_point(const PlaneGrid& g, const float* c, double x, double y) {
  return bilinear_clearance(g, [c](std::size_t p) { return c[p]; }, x, y);
}

// Between two layers, c_a (w = 0) and c_b (w = 1), linear in time: one cell found for both.
inline double clearance_between(const PlaneGrid& g, const float* c_a, const float* c_b, double w, double x,
                                double y) {
  return bilinear_clearance(g, [=](std::size_t p) { return (1 - w) * c_a[p] + w * c_b[p]; }, x, y);
}

// True when the straight leg (x0, y0) -> (x1, y1) stays in water (clearance(x, y) > 0):
// marched with steps of the clearance itself (a distance cannot fall to zero sooner), at
// least an eighth of a cell, so open water costs a few samples and shores are checked closely.
// clearance(x, y, f): at the point a fraction f along the leg, so that a moving vehicle can
// be checked against the clearance of the time it passes there (leg_in_water_in_time).
// start_clearance: clearance(x0, y0, 0) when the caller has it already (NaN: not known).
// end_clearance: where given, receives clearance(x1, y1, 1) of a clear leg, the next leg's
// start for a caller marching leg after leg (a path's steps).
template <class Clearance>
bool leg_in_water_along(const PlaneGrid& g, const Clearance& clearance, double x0, double y0, double x1, double y1,
                        double start_clearance = std::numeric_limits<double>::quiet_NaN(),
                        double* end_clearance = nullptr) {
  const double len = length(x1 - x0, y1 - y0);
  const double min_step = 0.125 * std::min(g.dx_m, g.dy_m);
  // The bilinear interpolant of a distance changes by up to sqrt(2) per metre along a
  // diagonal: steps of clearance / 1.5 cannot pass over its zero. The leg's end is sampled
  // even so: the clearances a flow holds are not all exact distances (flags, levels without
  // information, two layers blended in time), and stopping short of the end once it lay within
  // a sample's reach let a path into an obstacle (tests/test_mission_plan.cpp, 2026-12-20).
  double s = 0;
  while (true) {
    const double f = len > 0 ? std::min(s, len) / len : 0;
    const double phi = s == 0 && !std::isnan(start_clearance) ? start_clearance
                                                              : clearance(x0 + f * (x1 - x0), y0 + f * (y1 - y0), f);
    if (!(phi > 0)) return false;
    if (s >= len) {
      if (end_clearance) *end_clearance = phi;
      return true;
    }
    s += std::max(min_step, phi / 1.5);
  }
}

// The same for a clearance that does not change along the leg: clearance(x, y).
template <class Clearance>
bool leg_in_water(const PlaneGrid& g, const Clearance& clearance, double x0, double y0, double x1, double y1) {
  return leg_in_water_along(g, [&](double x, double y, double) { return clearance(x, y); }, x0, y0, x1, y1);
}

// The same over one layer of node clearances.
inline bool leg_in_water(const PlaneGrid& g, const float* clearance, double x0, double y0, double x1, double y1) {
  return leg_in_water(g, [&](double x, double y) { return clearance_at_point(g, clearance, x, y); }, x0, y0, x1, y1);
}

// A leg a vehicle flies from (x0, y0) at tau0 to (x1, y1) at tau1, tau the time as a fraction
// of the way between two layers of node clearances, c_a (tau = 0) and c_b (1): each point is
// checked against the clearance of the time the vehicle passes it, linear in time as the
// forecast's. A flat that floods meanwhile is open to the leg's later part (and one that
// dries closed): checked at the leg's start alone, legs onto a flooding flat were refused
// until it had flooded, and V along the Sado flats came out 1-4 % long (docs/solver.md).
inline bool leg_in_water_in_time(const PlaneGrid& g, const float* c_a, const float* c_b, double x0, double y0,
                                 double tau0, double x1, double y1, double tau1) {
  if (c_a == c_b) return leg_in_water(g, c_a, x0, y0, x1, y1);
  return leg_in_water_along(
      g,
      [&](double x, double y, double f) { return clearance_between(g, c_a, c_b, tau0 + f * (tau1 - tau0), x, y); },
      x0, y0, x1, y1);
}

// The clearance of a level function that is > 0 in water and <= 0 in an obstacle (a water
// depth less the least depth allowed, a wet fraction less 1/2; NaN: no information here).
// The boundary is placed on each grid edge whose ends differ in sign, where the level
// interpolated linearly along the edge is 0; a node's clearance is its distance to the
// nearest such point, signed, Euclidean up to `max_cells` cells and held at that beyond.
// Nodes without information count as water with the largest clearance, so that the
// smallest clearance of several sources is that of the sources that know.
void clearance_from_level(const PlaneGrid& g, const float* level, int max_cells, std::vector<float>& out);

// The clearance implied by node flags alone (1 = obstacle): the boundary halfway between an
// obstacle node and its water neighbour.
void clearance_from_flags(const PlaneGrid& g, const std::uint8_t* obstacle, int max_cells, std::vector<float>& out);

}  // namespace tideplan
