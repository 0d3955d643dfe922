#include "tests/support/reference_least_time.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <queue>
#include <stdexcept>

namespace tideplan::test {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// The field on a grid m times finer: each array bilinear between the coarse nodes (exact for
// the bilinear field the coarse nodes define); node flags from the clearance where there is
// one, else from the nearest coarse node.
FlowField refined_field(const FlowField& f, int m) {
  const PlaneGrid& c = f.grid;
  FlowField o;
  o.grid = {(c.nx - 1) * m + 1, (c.ny - 1) * m + 1, c.x0_m, c.y0_m, c.dx_m / m, c.dy_m / m};
  o.times = f.times;
  o.crs_wkt = f.crs_wkt;
  const std::size_t n = o.grid.size(), n0 = c.size(), layers = f.times.size();
  const bool clearance = !f.clearance_m.empty();
  o.u_mps.resize(n * layers);
  o.v_mps.resize(n * layers);
  o.obstacle.resize(n * layers);
  if (clearance) o.clearance_m.resize(n * layers);
  for (std::size_t k = 0; k < layers; ++k)
    for (int j = 0; j < o.grid.ny; ++j)
      for (int i = 0; i < o.grid.nx; ++i) {
        const int i0 = std::min(i / m, c.nx - 2), j0 = std::min(j / m, c.ny - 2);
        const double a = double(i) / m - i0, b = double(j) / m - j0;
        const std::size_t p0 = k * n0 + c.index(i0, j0), q = k * n + o.grid.index(i, j);
        auto at = [&](const auto& A) {
          return static_cast<float>((1 - a) * (1 - b) * A[p0] + a * (1 - b) * A[p0 + 1] + (1 - a) * b * A[p0 + c.nx] +
                                    a * b * A[p0 + c.nx + 1]);
        };
        o.u_mps[q] = at(f.u_mps);
        o.v_mps[q] = at(f.v_mps);
        if (clearance) {
          o.clearance_m[q] = at(f.clearance_m);
          o.obstacle[q] = !(o.clearance_m[q] > 0);
        } else {
          o.obstacle[q] = f.obstacle[k * n0 + c.index(i0 + (a > 0.5), j0 + (b > 0.5))];
        }
      }
  return o;
}
}  // namespace

ReferenceLeastTime::ReferenceLeastTime(const FlowField& flow, const TargetDisc& target, double speed_mps,
                                       const ReferenceOptions& options)
    : refined_(options.refine > 1 ? refined_field(flow, options.refine) : FlowField{}),
      flow_(options.refine > 1 ? refined_ : flow),
      target_(target),
      r_(speed_mps),
      opt_(options) {
  const PlaneGrid& g = flow_.grid;
  const std::size_t n = g.size(), layers = flow_.times.size();
  if (layers == 0 || g.nx < 2 || g.ny < 2) throw std::invalid_argument("reference: empty flow field");
  if (flow_.u_mps.size() != n * layers || flow_.v_mps.size() != n * layers)
    throw std::invalid_argument("reference: current arrays do not match the grid");
  has_clearance_ = !flow_.clearance_m.empty();
  if (has_clearance_ && flow_.clearance_m.size() != n * layers)
    throw std::invalid_argument("reference: clearance array does not match the grid");
  if (!has_clearance_ && flow_.obstacle.size() != n * layers)
    throw std::invalid_argument("reference: obstacle array does not match the grid");
  if (opt_.K < 1 || opt_.max_leg_m <= 0 || opt_.obstacle_step_m <= 0 || !(r_ > 0) || opt_.refine < 1 ||
      opt_.disc_edge_points < 0)
    throw std::invalid_argument("reference: bad options");

  if (layers > 1) {
    const double step = (flow_.times.back() - flow_.times.front()) / (layers - 1);
    bool even = step > 0;
    for (std::size_t k = 0; k < layers && even; ++k)
      even = std::fabs(flow_.times[k] - (flow_.times.front() + k * step)) < 1e-6 * step;
    if (even) {
      uniform_step_ = step;
      inv_step_ = 1 / step;
    }
  }
  // Headings: primitive vectors of the (2K+1)^2 stencil.
  for (int b = -opt_.K; b <= opt_.K; ++b)
    for (int a = -opt_.K; a <= opt_.K; ++a) {
      if ((a == 0 && b == 0) || std::gcd(std::abs(a), std::abs(b)) != 1) continue;
      Direction d{};
      d.a = a;
      d.b = b;
      const double ex = a * g.dx_m, ey = b * g.dy_m;
      d.length_m = std::hypot(ex, ey);
      d.ux = ex / d.length_m;
      d.uy = ey / d.length_m;
      d.legs = std::max(1, static_cast<int>(std::ceil(d.length_m / opt_.max_leg_m - 1e-9)));
      d.samples_per_leg = std::max(1, static_cast<int>(std::ceil(d.length_m / d.legs / opt_.obstacle_step_m - 1e-9)));
      dirs_.push_back(d);
    }

  // Water nodes per layer; intertidal nodes (water in some layer, obstacle in another).
  water_.resize(n * layers);
  for (std::size_t p = 0; p < n * layers; ++p)
    water_[p] = has_clearance_ ? flow_.clearance_m[p] > 0 : flow_.obstacle[p] == 0;
  intertidal_.assign(n, 0);
  for (std::size_t p = 0; p < n; ++p) {
    bool wet = false, dry = false;
    for (std::size_t k = 0; k < layers; ++k) (water_[k * n + p] ? wet : dry) = true;
    intertidal_[p] = wet && dry;
  }
  // Largest current magnitude at a water node: the current met anywhere is a convex
  // combination of such values, so never faster (the A* bound uses it).
  for (std::size_t p = 0; p < n * layers; ++p) {
    if (!water_[p]) continue;
    const double s = std::hypot(double(flow_.u_mps[p]), double(flow_.v_mps[p]));
    if (std::isfinite(s)) vmax_ = std::max(vmax_, s);
  }

  // Nodes where the current reaches the vehicle's speed at some time (it cannot always hold
  // station there).
  strong_.assign(n, 0);
  for (std::size_t p = 0; p < n * layers; ++p)
    if (water_[p] && std::hypot(double(flow_.u_mps[p]), double(flow_.v_mps[p])) >= r_) strong_[p % n] = 1;

  // Per layer and node, the largest current at a water node of the (2K+1) x (2K+1) box around
  // it: no edge from the node meets a faster one (a max filter, rows then columns).
  box_max_.assign(n * layers, 0);
  {
    std::vector<float> rows(n);
    for (std::size_t k = 0; k < layers; ++k) {
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) {
          float m = 0;
          for (int a = std::max(0, i - opt_.K); a <= std::min(g.nx - 1, i + opt_.K); ++a) {
            const std::size_t q = k * n + g.index(a, j);
            if (water_[q]) m = std::max(m, std::hypot(flow_.u_mps[q], flow_.v_mps[q]));
          }
          rows[g.index(i, j)] = m;
        }
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) {
          float m = 0;
          for (int b = std::max(0, j - opt_.K); b <= std::min(g.ny - 1, j + opt_.K); ++b) m = std::max(m, rows[g.index(i, b)]);
          box_max_[k * n + g.index(i, j)] = m;
        }
    }
  }

  // Summed-area tables of obstacle nodes, per layer.
  blocked_sat_.resize(layers);
  const int W = g.nx + 1;
  for (std::size_t k = 0; k < layers; ++k) {
    std::vector<std::int32_t>& sat = blocked_sat_[k];
    sat.assign(static_cast<std::size_t>(W) * (g.ny + 1), 0);
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const std::size_t p = k * n + g.index(i, j);
        const bool blocked = !water_[p];
        sat[(j + 1) * W + (i + 1)] = (blocked ? 1 : 0) + sat[j * W + (i + 1)] + sat[(j + 1) * W + i] - sat[j * W + i];
      }
  }
}

ReferenceLeastTime::Bracket ReferenceLeastTime::bracket(double t) const {
  const auto& T = flow_.times;
  if (T.size() == 1 || t <= T.front()) return {0, 0, 0.0};
  if (t >= T.back()) return {T.size() - 1, T.size() - 1, 0.0};
  if (uniform_step_ > 0) {  // evenly spaced times: no search
    std::size_t k0 = static_cast<std::size_t>((t - T.front()) * inv_step_);
    k0 = std::min(k0, T.size() - 2);
    while (k0 > 0 && T[k0] > t) --k0;
    while (k0 + 2 < T.size() && T[k0 + 1] <= t) ++k0;
    return {k0, k0 + 1, (t - T[k0]) / (T[k0 + 1] - T[k0])};
  }
  const std::size_t k1 = static_cast<std::size_t>(std::upper_bound(T.begin(), T.end(), t) - T.begin());
  const std::size_t k0 = k1 - 1;
  return {k0, k1, (t - T[k0]) / (T[k1] - T[k0])};
}

namespace {
// Bilinear weights at continuous node coordinates inside the grid's hull.
using Cell = detail::ReferenceCell;
Cell cell_at(const PlaneGrid& g, double fi, double fj) {
  int i0 = static_cast<int>(std::floor(fi)), j0 = static_cast<int>(std::floor(fj));
  i0 = std::clamp(i0, 0, g.nx - 2);
  j0 = std::clamp(j0, 0, g.ny - 2);
  const double a = std::clamp(fi - i0, 0.0, 1.0), b = std::clamp(fj - j0, 0.0, 1.0);
  const std::size_t p = g.index(i0, j0);
  return {p, p + 1, p + g.nx, p + g.nx + 1, (1 - a) * (1 - b), a * (1 - b), (1 - a) * b, a * b};
}
template <class T>
double bilinear(const T* f, const Cell& c) {
  return c.w00 * f[c.p00] + c.w10 * f[c.p10] + c.w01 * f[c.p01] + c.w11 * f[c.p11];
}
bool in_hull(const PlaneGrid& g, double fi, double fj) {
  constexpr double e = 1e-9;
  return fi >= -e && fj >= -e && fi <= g.nx - 1 + e && fj <= g.ny - 1 + e;
}
}  // namespace

bool ReferenceLeastTime::layer_current(std::size_t k, const Cell& c, double& vx, double& vy) const {
  const std::size_t n = flow_.grid.size();
  const std::size_t p[4] = {c.p00, c.p10, c.p01, c.p11};
  const double w[4] = {c.w00, c.w10, c.w01, c.w11};
  double sw = 0, sx = 0, sy = 0;
  for (int m = 0; m < 4; ++m) {
    const std::size_t q = k * n + p[m];
    if ((opt_.water_only_currents && !water_[q]) || w[m] <= 0) continue;
    sw += w[m];
    sx += w[m] * flow_.u_mps[q];
    sy += w[m] * flow_.v_mps[q];
  }
  if (sw <= 0) return false;
  vx = sx / sw;
  vy = sy / sw;
  return true;
}

void ReferenceLeastTime::current(double fi, double fj, double t, double& vx, double& vy) const {
  // Bilinear over the water corners of the cell, renormalised (the currents a flow file holds
  // at obstacle nodes, dry flats or land, are not what the vehicle meets); linear in time.
  const Bracket br = bracket(t);
  const Cell c = cell_at(flow_.grid, fi, fj);
  double ax = 0, ay = 0, bx = 0, by = 0;
  const bool a = layer_current(br.k0, c, ax, ay);
  const bool b = br.w1 > 0 && layer_current(br.k1, c, bx, by);
  if (a && b) {
    vx = (1 - br.w1) * ax + br.w1 * bx;
    vy = (1 - br.w1) * ay + br.w1 * by;
  } else if (a || b) {
    vx = a ? ax : bx;
    vy = a ? ay : by;
  } else {
    vx = vy = 0;  // no water corner in either layer (the point is then in an obstacle)
  }
}

bool ReferenceLeastTime::ground_speed(double fi, double fj, double t, double ux, double uy, bool slow, double& s,
                                      double& max_ratio) const {
  double vx, vy;
  current(fi, fj, t, vx, vy);
  const double v2 = vx * vx + vy * vy;
  max_ratio = std::max(max_ratio, std::sqrt(v2) / r_);
  const double dv = ux * vx + uy * vy;
  const double arg = r_ * r_ - v2 + dv * dv;
  if (!(arg >= 0)) return false;  // also NaN
  // The two headings that keep the ground track along d: the faster one, or (slow: drifting
  // with a current stronger than the vehicle, heading against it) the slower one.
  s = slow ? dv - std::sqrt(arg) : dv + std::sqrt(arg);
  return s > 1e-9;
}

bool ReferenceLeastTime::leg_time(double fi, double fj, double t, double ux, double uy, bool slow, double dist_m,
                                  double guess, double& tau, double& max_ratio) const {
  // Usually one step: the speed at the leg's mid-time, iterated. A slow leg (longer than
  // max_step_time_s) is integrated in steps of that length, the current changing with time.
  tau = 0;
  double left = dist_m, time = t, s;
  if (left <= 0) return true;
  for (int step = 0; step < 100000; ++step) {
    // The first estimate of the leg's time: `guess` (the previous leg's), else the speed now.
    double dt = guess;
    if (!(guess > 0) || step > 0) {
      if (!ground_speed(fi, fj, time, ux, uy, slow, s, max_ratio)) return false;
      dt = left / s;
    }
    for (int it = 0; it < std::max(opt_.time_iterations, 1); ++it) {
      if (!ground_speed(fi, fj, time + 0.5 * std::min(dt, opt_.max_step_time_s), ux, uy, slow, s, max_ratio))
        return false;
      dt = left / s;
    }
    if (dt <= opt_.max_step_time_s) {
      tau += dt;
      return true;
    }
    // A full step at the mid-step speed, then on.
    if (!ground_speed(fi, fj, time + 0.5 * opt_.max_step_time_s, ux, uy, slow, s, max_ratio)) return false;
    left -= s * opt_.max_step_time_s;
    tau += opt_.max_step_time_s;
    time += opt_.max_step_time_s;
    if (left <= 0) return true;
  }
  return false;
}

bool ReferenceLeastTime::can_hold(std::size_t p, double t0, double t1) const {
  const PlaneGrid& g = flow_.grid;
  return can_hold_at(static_cast<double>(p % g.nx), static_cast<double>(p / g.nx), t0, t1);
}

bool ReferenceLeastTime::can_hold_at(double fi, double fj, double t0, double t1) const {
  auto holds = [&](double t) {
    double vx, vy;
    current(fi, fj, t, vx, vy);
    return std::hypot(vx, vy) < r_ && in_water(fi, fj, t);
  };
  if (!holds(t0) || !holds(t1)) return false;
  // |v| is convex in time between forecast layers: its maximum is at an end or a layer.
  const auto& T = flow_.times;
  for (auto it = std::upper_bound(T.begin(), T.end(), t0); it != T.end() && *it < t1; ++it)
    if (!holds(*it)) return false;
  return true;
}

bool ReferenceLeastTime::in_water(double fi, double fj, double t) const {
  const PlaneGrid& g = flow_.grid;
  if (!in_hull(g, fi, fj)) return false;
  const Bracket br = bracket(t);
  const std::size_t n = g.size();
  if (has_clearance_) {
    const Cell c = cell_at(g, fi, fj);
    double cl = bilinear(&flow_.clearance_m[br.k0 * n], c);
    if (br.w1 > 0) cl = (1 - br.w1) * cl + br.w1 * bilinear(&flow_.clearance_m[br.k1 * n], c);
    return cl > 0;
  }
  const int i = std::clamp(static_cast<int>(std::lround(fi)), 0, g.nx - 1);
  const int j = std::clamp(static_cast<int>(std::lround(fj)), 0, g.ny - 1);
  const std::size_t p = g.index(i, j);
  if (opt_.flags_either_layer) return !flow_.obstacle[br.k0 * n + p] && !(br.w1 > 0 && flow_.obstacle[br.k1 * n + p]);
  return !flow_.obstacle[(br.w1 > 0.5 ? br.k1 : br.k0) * n + p];
}

bool ReferenceLeastTime::box_clear(int i0, int j0, int i1, int j1, double t_from, double t_to) const {
  const PlaneGrid& g = flow_.grid;
  if (i0 > i1) std::swap(i0, i1);
  if (j0 > j1) std::swap(j0, j1);
  if (i0 < 0 || j0 < 0 || i1 >= g.nx || j1 >= g.ny) return false;
  const std::size_t k_from = bracket(t_from).k0, k_to = bracket(t_to).k1;
  const int W = g.nx + 1;
  for (std::size_t k = k_from; k <= k_to; ++k) {
    const auto& s = blocked_sat_[k];
    const int count = s[(j1 + 1) * W + (i1 + 1)] - s[j0 * W + (i1 + 1)] - s[(j1 + 1) * W + i0] + s[j0 * W + i0];
    if (count != 0) return false;
  }
  return true;
}

bool ReferenceLeastTime::segment_meets_disc(double fi0, double fj0, double fi1, double fj1) const {
  const PlaneGrid& g = flow_.grid;
  const double ax = g.x0_m + fi0 * g.dx_m - target_.x_m, ay = g.y0_m + fj0 * g.dy_m - target_.y_m;
  const double bx = (fi1 - fi0) * g.dx_m, by = (fj1 - fj0) * g.dy_m;
  const double f = std::clamp(-(ax * bx + ay * by) / (bx * bx + by * by), 0.0, 1.0);
  return std::hypot(ax + f * bx, ay + f * by) <= target_.radius_m;
}

double ReferenceLeastTime::local_max_current(std::size_t p, double t_a, double t_b) const {
  const std::size_t n = flow_.grid.size();
  const std::size_t k0 = bracket(t_a).k0, k1 = std::isfinite(t_b) ? bracket(t_b).k1 : flow_.times.size() - 1;
  float m = 0;
  for (std::size_t k = k0; k <= k1; ++k) m = std::max(m, box_max_[k * n + p]);
  return m;
}

double ReferenceLeastTime::reopening(double fi, double fj, double ts) const {
  // The first time after ts at which the point is in water again by the obstacle rule of
  // in_water: the nearest node's flag (water from the layer on where it is water), or the
  // clearance, linear in time (its zero crossing in the interval where it turns positive).
  const PlaneGrid& g = flow_.grid;
  const std::size_t n = g.size(), layers = flow_.times.size();
  const std::size_t k0 = bracket(ts).k0;
  if (!has_clearance_) {
    const int i = std::clamp(static_cast<int>(std::lround(fi)), 0, g.nx - 1);
    const int j = std::clamp(static_cast<int>(std::lround(fj)), 0, g.ny - 1);
    const std::size_t q = g.index(i, j);
    if (!intertidal_[q]) return kInf;
    for (std::size_t k = k0 + 1; k < layers; ++k)
      if (water_[k * n + q]) return flow_.times[k];
    return kInf;
  }
  const Cell c = cell_at(g, fi, fj);
  if (!intertidal_[c.p00] && !intertidal_[c.p10] && !intertidal_[c.p01] && !intertidal_[c.p11]) return kInf;
  double before = bilinear(&flow_.clearance_m[k0 * n], c);
  for (std::size_t k = k0 + 1; k < layers; ++k) {
    const double now = bilinear(&flow_.clearance_m[k * n], c);
    if (now > 0) {
      const double f = before < 0 ? -before / (now - before) : 0.0;
      return std::max(ts, flow_.times[k - 1] + f * (flow_.times[k] - flow_.times[k - 1]));
    }
    before = now;
  }
  return kInf;
}

double ReferenceLeastTime::heuristic(double fi, double fj) const {
  if (!opt_.lower_bound_pruning) return 0;
  const PlaneGrid& g = flow_.grid;
  const double ex = g.x0_m + fi * g.dx_m - target_.x_m, ey = g.y0_m + fj * g.dy_m - target_.y_m;
  const double d = std::sqrt(ex * ex + ey * ey) - target_.radius_m;
  return std::max(d, 0.0) / (r_ + vmax_);
}

ReferenceLeastTime::EdgeOutcome ReferenceLeastTime::edge(double fi0, double fj0, double fi1, double fj1, double ux,
                                                         double uy, double length_m, int legs, int samples_per_leg,
                                                         double t, bool slow) const {
  const PlaneGrid& g = flow_.grid;
  EdgeOutcome out;
  const double leg_m = length_m / legs;
  // Leg times first (legs stop at the one that enters the disc).
  double leg_start[64], leg_tau[64];
  double* starts = legs <= 64 ? leg_start : nullptr;
  double* taus = legs <= 64 ? leg_tau : nullptr;
  std::vector<double> big_start, big_tau;
  if (!starts) {
    big_start.resize(legs);
    big_tau.resize(legs);
    starts = big_start.data();
    taus = big_tau.data();
  }
  const double X0 = g.x0_m + fi0 * g.dx_m, Y0 = g.y0_m + fj0 * g.dy_m;
  const double ex = (fi1 - fi0) * g.dx_m, ey = (fj1 - fj0) * g.dy_m;
  double tt = t;
  int last_leg = legs - 1;
  double entry_fraction = -1;  // within the last leg, when the edge enters the disc
  double entry_tau = 0;        // time from that leg's start to the crossing point
  const bool meets_disc = segment_meets_disc(fi0, fj0, fi1, fj1);
  for (int l = 0; l < legs; ++l) {
    const double f_mid = (l + 0.5) / legs;
    const double fim = fi0 + f_mid * (fi1 - fi0), fjm = fj0 + f_mid * (fj1 - fj0);
    double tau;
    if (!leg_time(fim, fjm, tt, ux, uy, slow, leg_m, l > 0 ? taus[l - 1] : 0.0, tau, out.max_ratio)) {
      out.blocked = Blocked::current;
      return out;
    }
    starts[l] = tt;
    taus[l] = tau;
    // Does this leg enter the disc? P(f) = A + f (B - A), f in [0, 1], A outside.
    if (!meets_disc) {
      tt += tau;
      continue;
    }
    const double ax = X0 + double(l) / legs * ex - target_.x_m, ay = Y0 + double(l) / legs * ey - target_.y_m;
    const double bx = ex / legs, by = ey / legs;
    const double qa = bx * bx + by * by, qb = 2 * (ax * bx + ay * by), qc = ax * ax + ay * ay - target_.radius_m * target_.radius_m;
    const double disc = qb * qb - 4 * qa * qc;
    if (qc > 0 && disc >= 0) {
      const double f = (-qb - std::sqrt(disc)) / (2 * qa);
      if (f >= 0 && f <= 1) {
        entry_fraction = f;
        last_leg = l;
        // Time to the crossing point (not f tau: the speed may change along a slow leg).
        if (!leg_time(fim, fjm, tt, ux, uy, slow, f * leg_m, f * tau, entry_tau, out.max_ratio)) {
          out.blocked = Blocked::current;
          return out;
        }
        break;
      }
    }
    tt += tau;
  }
  // Obstacles along the legs travelled (only up to the crossing point on the last one).
  {
    const double t_end = starts[last_leg] + taus[last_leg];
    const int i0 = static_cast<int>(std::floor(std::min(fi0, fi1) + 1e-9)), i1 = static_cast<int>(std::ceil(std::max(fi0, fi1) - 1e-9));
    const int j0 = static_cast<int>(std::floor(std::min(fj0, fj1) + 1e-9)), j1 = static_cast<int>(std::ceil(std::max(fj0, fj1) - 1e-9));
    const bool clear = has_clearance_ ? box_clear(i0, j0, i1, j1, t, t_end)
                                      // nearest-node flags: the nodes within half a cell of the edge
                                      : box_clear(static_cast<int>(std::lround(std::min(fi0, fi1))),
                                                  static_cast<int>(std::lround(std::min(fj0, fj1))),
                                                  static_cast<int>(std::lround(std::max(fi0, fi1))),
                                                  static_cast<int>(std::lround(std::max(fj0, fj1))), t, t_end);
    if (!clear) {
      for (int l = 0; l <= last_leg; ++l) {
        const double f_stop = l == last_leg && entry_fraction >= 0 ? entry_fraction : 1.0;
        for (int m = 0; m <= samples_per_leg; ++m) {
          double f = double(m) / samples_per_leg;
          if (l > 0 && m == 0) continue;  // the previous leg's end
          bool last = false;
          if (f >= f_stop) {
            f = f_stop;
            last = true;
          }
          const double fe = (l + f) / legs;
          const double fi = fi0 + fe * (fi1 - fi0), fj = fj0 + fe * (fj1 - fj0);
          const double ts = starts[l] + f * taus[l];
          if (!in_water(fi, fj, ts)) {
            const double reopen = reopening(fi, fj, ts);
            out.blocked = std::isfinite(reopen) ? Blocked::tidal_obstacle : Blocked::obstacle;
            out.reopen_delay = reopen - ts;
            return out;
          }
          if (last) break;
        }
      }
    }
  }
  out.feasible = true;
  out.blocked = Blocked::none;
  if (entry_fraction >= 0) {
    out.hits_target = true;
    out.target_arrival = starts[last_leg] + entry_tau;
    const double fe = (last_leg + entry_fraction) / legs;
    out.entry_x = X0 + fe * ex;
    out.entry_y = Y0 + fe * ey;
  } else {
    out.arrival = starts[legs - 1] + taus[legs - 1];
  }
  return out;
}

LeastTimeResult ReferenceLeastTime::solve(const LeastTimeQuery& q) const {
  const PlaneGrid& g = flow_.grid;
  LeastTimeResult res;
  if (target_.contains(q.x, q.y)) {
    res.seconds = 0;
    return res;
  }
  const double fi = g.fi(q.x), fj = g.fj(q.y);
  if (!in_hull(g, fi, fj) || !in_water(fi, fj, q.t0)) return res;
  const double t_limit = std::min(q.t0 + opt_.max_time_s, q.deadline);
  const std::size_t n = g.size();
  const bool drift = opt_.drift_step_s > 0;

  // Labels: arrivals at nodes, each with the label it came from.
  struct Label {
    double t, depart;  // arrival here; departure from the parent (later than its arrival: a wait)
    long parent;       // -1: the source
    std::size_t node;
    float ratio;  // largest |v| / r along the way
    bool waited;
    bool drifted;  // came the slow way (drifting) from its parent
  };
  std::vector<Label> labels;
  labels.reserve(4096);
  std::vector<double> arrival(n, kInf);         // earliest label offered per node
  std::vector<double> last_settled(n, -kInf);   // latest settled label per node
  std::vector<std::uint8_t> settled(n, 0);
  struct Event {
    double key, t;
    std::size_t label;
    bool wait;  // a wait at this settled label's node until t, not an arrival
    bool operator>(const Event& o) const { return key > o.key || (key == o.key && t > o.t); }
  };
  std::priority_queue<Event, std::vector<Event>, std::greater<Event>> heap;
  // The earliest arrival at the disc found so far, and how.
  double best = kInf, target_x = 0, target_y = 0, target_depart = 0;
  float best_ratio = 0;
  long target_label = -2;
  bool best_waited = false, target_drifted = false;

  auto push_label = [&](double t, double t_dep, long from, std::size_t p, float ratio, bool waited, bool drifted) {
    labels.push_back({t, t_dep, from, p, ratio, waited, drifted});
    arrival[p] = std::min(arrival[p], t);
    heap.push({t + heuristic(static_cast<double>(p % g.nx), static_cast<double>(p / g.nx)), t, labels.size() - 1, false});
  };
  // Edge outcome `e` from label `from` (-1: the source) left at t_dep, towards node p.
  auto offer = [&](const EdgeOutcome& e, long from, double t_dep, std::size_t p, bool drifted = false) {
    if (!e.feasible) return;
    const float ratio = static_cast<float>(std::max(e.max_ratio, from >= 0 ? double(labels[from].ratio) : 0.0));
    const bool waited = from >= 0 && (labels[from].waited || t_dep > labels[from].t);
    if (e.hits_target) {
      if (e.target_arrival <= t_limit && e.target_arrival < best) {
        best = e.target_arrival;
        best_ratio = ratio;
        best_waited = waited;
        target_label = from;
        target_depart = t_dep;
        target_drifted = drifted;
        target_x = e.entry_x;
        target_y = e.entry_y;
      }
      return;
    }
    if (e.arrival > t_limit) return;
    // An earlier arrival is a new label; so is, with drift, one at least drift_step_s later
    // at a node where the current may be too strong to wait.
    const bool later = drift && strong_[p] && e.arrival >= (settled[p] ? last_settled[p] : arrival[p]) + opt_.drift_step_s;
    if ((!settled[p] && e.arrival < arrival[p]) || later) push_label(e.arrival, t_dep, from, p, ratio, waited, drifted);
  };
  // Per node, the edges on which leaving later may still pay (a bit per direction): a wait
  // re-evaluates only those.
  const std::size_t words = (dirs_.size() + 63) / 64;
  std::vector<std::uint64_t> open_edges(opt_.wait_step_s > 0 ? n * words : 0, 0);
  // Straight edges from (fi, fj) to points round the disc's edge, those facing it.
  auto to_disc_edge = [&](long from, double fi0, double fj0, double t_dep) {
    const double x0 = g.x(0) + fi0 * g.dx_m, y0 = g.y(0) + fj0 * g.dy_m;
    for (int m = 0; m < opt_.disc_edge_points; ++m) {
      const double a = 2 * M_PI * m / opt_.disc_edge_points;
      const double bx = target_.x_m + target_.radius_m * std::cos(a), by = target_.y_m + target_.radius_m * std::sin(a);
      if ((bx - target_.x_m) * (x0 - target_.x_m) + (by - target_.y_m) * (y0 - target_.y_m) <= 0) continue;
      const EdgeOutcome e = straight_edge(fi0, fj0, g.fi(bx), g.fj(by), t_dep, true, opt_.max_leg_m, opt_.obstacle_step_m);
      ++res.edges;
      if (e.hits_target) offer(e, from, t_dep, 0);
    }
  };
  // Nodes from which the disc's edge is joined directly.
  std::vector<std::uint8_t> near_disc(opt_.disc_edge_points > 0 ? n : 0, 0);
  if (opt_.disc_edge_points > 0) {
    const double reach = target_.radius_m + opt_.K * std::max(g.dx_m, g.dy_m);
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i)
        near_disc[g.index(i, j)] = std::hypot(g.x(i) - target_.x_m, g.y(j) - target_.y_m) <= reach;
  }
  // Edges from label li's node left at t_dep; returns how many may gain from leaving later.
  auto expand = [&](std::size_t li, double t_dep, bool after_wait) {
    const std::size_t p = labels[li].node;
    const int i = static_cast<int>(p % g.nx), j = static_cast<int>(p / g.nx);
    // Drifting: where the vehicle cannot hold station, also the slowest way along each edge.
    bool slow_too = false;
    if (drift && !after_wait && strong_[p]) {
      double vx, vy;
      current(i, j, t_dep, vx, vy);
      slow_too = std::hypot(vx, vy) >= r_;
    }
    double next = kInf;  // when leaving later may pay first
    for (std::size_t k = 0; k < dirs_.size(); ++k) {
      const Direction& d = dirs_[k];
      std::uint64_t* word = opt_.wait_step_s > 0 ? &open_edges[p * words + k / 64] : nullptr;
      const std::uint64_t bit = std::uint64_t(1) << (k % 64);
      if (after_wait && !(*word & bit)) continue;
      if (word) *word &= ~bit;
      const int i2 = i + d.a, j2 = j + d.b;
      if (i2 < 0 || j2 < 0 || i2 >= g.nx || j2 >= g.ny) continue;
      const std::size_t p2 = g.index(i2, j2);
      // A settled end node, or one already reached sooner than this edge could, gains
      // nothing (unless drifting there may pay), nor does it when the edge crosses the disc.
      // No crossing between t_a and t_b is quicker than this (the fastest current near p then).
      auto quickest = [&](double t_a, double t_b) { return d.length_m / (r_ + local_max_current(p, t_a, t_b)); };
      const bool may_drift = drift && strong_[p2];
      const bool gains =
          may_drift || (!settled[p2] && (!std::isfinite(arrival[p2]) || arrival[p2] > t_dep + quickest(t_dep, arrival[p2])));
      const bool to_disc = segment_meets_disc(i, j, i2, j2);
      if (!gains && !to_disc) continue;
      const EdgeOutcome e = edge(i, j, i2, j2, d.ux, d.uy, d.length_m, d.legs, d.samples_per_leg, t_dep, false);
      ++res.edges;
      offer(e, static_cast<long>(li), t_dep, p2);
      if (slow_too && (may_drift || to_disc))
        offer(edge(i, j, i2, j2, d.ux, d.uy, d.length_m, d.legs, d.samples_per_leg, t_dep, true), static_cast<long>(li),
              t_dep, p2, true);
      // Could leaving later still pay on this edge? When it is blocked by the current, or
      // slower than a wait step plus the quickest possible crossing (then: a wait step later),
      // or blocked by a flat that floods later (then: when it may have flooded); and its end
      // is still open to improvement by then (or it is the disc).
      if (!word) continue;
      double t_w = t_dep + opt_.wait_step_s;
      const double t_e = e.hits_target ? e.target_arrival : e.arrival;
      bool later_may_pay = e.blocked == Blocked::current || (e.feasible && t_e > t_w + quickest(t_w, t_e));
      if (e.blocked == Blocked::tidal_obstacle) {
        t_w = t_dep + std::max(e.reopen_delay, 60.0);
        later_may_pay = true;
      }
      const bool end_open =
          to_disc || (!settled[p2] && (!std::isfinite(arrival[p2]) || arrival[p2] > t_w + quickest(t_w, arrival[p2])));
      if (later_may_pay && end_open) {
        *word |= bit;
        next = std::min(next, t_w);
      }
    }
    if (opt_.disc_edge_points > 0 && near_disc[p]) to_disc_edge(static_cast<long>(li), i, j, t_dep);
    return next;
  };
  auto maybe_wait = [&](std::size_t li, double t, double t1) {
    if (opt_.wait_step_s <= 0 || !(t1 <= t_limit)) return;
    const std::size_t p = labels[li].node;
    if (!can_hold(p, t, t1)) return;
    heap.push({t1 + heuristic(static_cast<double>(p % g.nx), static_cast<double>(p / g.nx)), t1, li, true});
  };

  const int si = static_cast<int>(std::lround(fi)), sj = static_cast<int>(std::lround(fj));
  if (std::fabs(fi - si) < 1e-6 && std::fabs(fj - sj) < 1e-6) {
    push_label(q.t0, q.t0, -1, g.index(si, sj), 0.0f, false, false);
  } else {
    // A source off the nodes: straight edges to every node of the box around it.
    const int ci = static_cast<int>(std::floor(fi)), cj = static_cast<int>(std::floor(fj));
    for (int j = cj - opt_.K + 1; j <= cj + opt_.K; ++j)
      for (int i = ci - opt_.K + 1; i <= ci + opt_.K; ++i) {
        if (i < 0 || j < 0 || i >= g.nx || j >= g.ny) continue;
        offer(straight_edge(fi, fj, i, j, q.t0, false, opt_.max_leg_m, opt_.obstacle_step_m), -1, q.t0, g.index(i, j));
      }
    if (opt_.disc_edge_points > 0 &&
        std::hypot(q.x - target_.x_m, q.y - target_.y_m) <= target_.radius_m + opt_.K * std::max(g.dx_m, g.dy_m))
      to_disc_edge(-1, fi, fj, q.t0);
  }

  while (!heap.empty()) {
    const Event ev = heap.top();
    heap.pop();
    if (ev.key >= best) break;  // every later arrival at the disc is at least this key
    if (ev.wait) {
      ++res.waits;
      // Leave later, towards what is still open, and wait on while that pays.
      maybe_wait(ev.label, ev.t, expand(ev.label, ev.t, true));
      continue;
    }
    const std::size_t p = labels[ev.label].node;
    if (settled[p]) {
      // Settled again only with drift, at a later arrival that waiting there could not match.
      if (!drift || !strong_[p] || ev.t < last_settled[p] + opt_.drift_step_s || can_hold(p, last_settled[p], ev.t))
        continue;
    }
    settled[p] = 1;
    last_settled[p] = ev.t;
    ++res.settled;
    maybe_wait(ev.label, ev.t, expand(ev.label, ev.t, false));
  }
  if (!std::isfinite(best)) return res;
  res.seconds = best - q.t0;
  res.graph_seconds = res.seconds;
  res.max_current_ratio = best_ratio;
  res.waited = best_waited;
  const bool polishing = opt_.polish_levels > 0;
  if (opt_.keep_path || polishing) {
    // Backwards: the entry point, then each label (its departure, when it waited, and its arrival).
    res.path.push_back({best, target_x, target_y});
    double dep = target_depart;
    bool drifts_on = target_drifted;  // how the way on from the label below is taken
    for (long li = target_label; li >= 0; li = labels[li].parent) {
      const Label& L = labels[li];
      const double x = g.x(static_cast<int>(L.node % g.nx)), y = g.y(static_cast<int>(L.node / g.nx));
      if (dep > L.t) res.path.push_back({dep, x, y, drifts_on}), drifts_on = false;
      res.path.push_back({L.t, x, y, drifts_on});
      dep = L.depart;
      drifts_on = L.drifted;
    }
    if (res.path.back().x_m != q.x || res.path.back().y_m != q.y) res.path.push_back({q.t0, q.x, q.y});
    std::reverse(res.path.begin(), res.path.end());
  }
  if (polishing) {
    std::vector<PathPoint> polished = res.path;
    const double arrival = polish(polished, q.t0);
    if (arrival < best) {
      res.seconds = arrival - q.t0;
      res.path = std::move(polished);
    }
    if (!opt_.keep_path) res.path.clear();
  }
  return res;
}

ReferenceLeastTime::EdgeOutcome ReferenceLeastTime::straight_edge(double fi0, double fj0, double fi1, double fj1,
                                                                  double t, bool to_disc, double leg_m,
                                                                  double obstacle_step_m, bool slow) const {
  const PlaneGrid& g = flow_.grid;
  const double ex = (fi1 - fi0) * g.dx_m, ey = (fj1 - fj0) * g.dy_m, L = std::hypot(ex, ey);
  if (!(L > 0)) return {};
  const double over = to_disc ? 1 + 1e-3 * target_.radius_m / L : 1.0;
  const int legs = std::max(1, static_cast<int>(std::ceil(L / leg_m - 1e-9)));
  const int spl = std::max(1, static_cast<int>(std::ceil(L / legs / obstacle_step_m - 1e-9)));
  return edge(fi0, fj0, fi0 + over * (fi1 - fi0), fj0 + over * (fj1 - fj0), ex / L, ey / L, over * L, legs, spl, t,
              slow);
}

double ReferenceLeastTime::polish(std::vector<PathPoint>& path, double t0) const {
  const PlaneGrid& g = flow_.grid;
  if (path.size() < 2) return kInf;
  // Vertices in node coordinates, one at least every polish_spacing_m; the last on the disc's
  // edge. A wait of the path (two points at one place) becomes a hold at its vertex.
  std::vector<double> I, J, H;  // H: the hold at a vertex before leaving it, s
  std::vector<std::uint8_t> D;  // the edge from vertex k drifts
  double pending_hold = 0;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const double L = std::hypot(path[k + 1].x_m - path[k].x_m, path[k + 1].y_m - path[k].y_m);
    if (!(L > 0)) {
      pending_hold += std::max(0.0, path[k + 1].t - path[k].t);
      continue;
    }
    const int pieces = std::max(1, static_cast<int>(std::ceil(L / opt_.polish_spacing_m - 1e-9)));
    for (int m = 0; m < pieces; ++m) {
      const double f = double(m) / pieces;
      I.push_back(g.fi(path[k].x_m + f * (path[k + 1].x_m - path[k].x_m)));
      J.push_back(g.fj(path[k].y_m + f * (path[k + 1].y_m - path[k].y_m)));
      D.push_back(path[k].drifts);
      H.push_back(m == 0 ? pending_hold : 0.0);
    }
    pending_hold = 0;
  }
  std::size_t n = I.size();  // index of the entry point
  if (n == 0) return kInf;
  double entry_angle = std::atan2(path.back().y_m - target_.y_m, path.back().x_m - target_.x_m);
  auto entry_i = [&](double a) { return g.fi(target_.x_m + target_.radius_m * std::cos(a)); };
  auto entry_j = [&](double a) { return g.fj(target_.y_m + target_.radius_m * std::sin(a)); };
  I.push_back(entry_i(entry_angle));
  J.push_back(entry_j(entry_angle));
  H.push_back(0);
  // Arrival at vertex k + 1 (the disc when k + 1 == n) from (fi, fj) at vertex k's place, leaving
  // at t; +inf when infeasible (or when an edge before the last enters the disc).
  auto leg = [&](double fi, double fj, double fi1, double fj1, double t, bool last, bool slow) {
    const EdgeOutcome e =
        straight_edge(fi, fj, fi1, fj1, t, last, opt_.polish_leg_m, opt_.polish_obstacle_step_m, slow);
    if (!e.feasible || e.hits_target != last) return kInf;
    return last ? e.target_arrival : e.arrival;
  };
  auto reach = [&](std::size_t k, double fi, double fj, double fi1, double fj1, double t) {
    return leg(fi, fj, fi1, fj1, t, k + 1 == n, D[k]);
  };
  std::vector<double> T(n + 1);  // arrival at each vertex
  T[0] = t0;
  // Whether the vehicle, at vertex k's place (fi, fj) at t, can leave hold seconds later: by
  // holding station there, or, where the current is too strong for that, by coming along the
  // edge before more slowly (any time up to its drifting way's, the slower heading that keeps
  // the track: the arrival moves continuously between the two as the heading turns).
  auto can_delay = [&](std::size_t k, double fi, double fj, double t, double hold) {
    if (can_hold_at(fi, fj, t, t + hold)) return true;
    if (k == 0 || D[k - 1]) return false;
    return leg(I[k - 1], J[k - 1], fi, fj, T[k - 1] + H[k - 1], false, true) >= t + hold;
  };
  // Arrival at vertex k's place (fi, fj) at t, then its hold: the departure, or +inf.
  auto depart = [&](std::size_t k, double fi, double fj, double t) {
    if (!std::isfinite(t)) return kInf;
    return H[k] > 0 && !can_delay(k, fi, fj, t, H[k]) ? kInf : t + H[k];
  };
  static constexpr int kMoves = 8;
  static constexpr double kDi[kMoves] = {1, -1, 0, 0, M_SQRT1_2, -M_SQRT1_2, M_SQRT1_2, -M_SQRT1_2};
  static constexpr double kDj[kMoves] = {0, 0, 1, -1, M_SQRT1_2, M_SQRT1_2, -M_SQRT1_2, -M_SQRT1_2};
  // Timed in the finer legs, the search's path may graze land between its coarser samples, or
  // cross a current as strong as the vehicle in one leg that it cannot hold in several, or come
  // a little sooner to an edge that the current then blocks: such an edge moves its end vertex
  // the least way (up to a quarter of the spacing) that clears it, or else (the last edge)
  // moves its entry point along the disc's edge (up to the spacing) or goes straight to the
  // disc from a vertex before, or else leaves later (up to a wait step, holding station or
  // coming along the edge before more slowly), or else bends at a vertex inserted beside its
  // middle (up to half the spacing off).
  // The entry point moved to angle a on the disc's edge, kept when the last edge arrives sooner.
  auto try_entry = [&](double a) {
    const double tn = reach(n - 1, I[n - 1], J[n - 1], entry_i(a), entry_j(a), T[n - 1] + H[n - 1]);
    if (!(tn < T[n])) return;
    entry_angle = a;
    I[n] = entry_i(a);
    J[n] = entry_j(a);
    T[n] = tn;
  };
  if (H[0] > 0 && !can_delay(0, I[0], J[0], t0, H[0])) return kInf;
  for (std::size_t k = 0; k < n; ++k) {
    T[k + 1] = reach(k, I[k], J[k], I[k + 1], J[k + 1], T[k] + H[k]);
    for (double h = 1; !std::isfinite(T[k + 1]) && k + 1 < n && h <= opt_.polish_spacing_m / 4; h *= 2)
      for (int m = 0; m < kMoves; ++m) {
        const double ci = I[k + 1] + kDi[m] * h / g.dx_m, cj = J[k + 1] + kDj[m] * h / g.dy_m;
        const double tc = reach(k, I[k], J[k], ci, cj, T[k] + H[k]);
        if (tc < T[k + 1]) {
          T[k + 1] = tc;
          I[k + 1] = ci;
          J[k + 1] = cj;
        }
      }
    // The last edge: its entry point moved along the disc's edge.
    for (double d = 1; !std::isfinite(T[k + 1]) && k + 1 == n && d <= opt_.polish_spacing_m; d *= 2)
      for (const double side : {1.0, -1.0}) try_entry(entry_angle + side * d / target_.radius_m);
    // Or straight to the disc, anywhere on its facing side, from this vertex or one of the
    // three before it (a vertex the repairs above moved may face a current across the last edge).
    for (std::size_t back = 0; !std::isfinite(T[k + 1]) && k + 1 == n && back <= std::min<std::size_t>(3, k); ++back) {
      const std::size_t v = k - back;
      const double x0 = g.x0_m + I[v] * g.dx_m, y0 = g.y0_m + J[v] * g.dy_m;
      const int points = std::max(opt_.disc_edge_points, 64);
      double best_a = 0, best_tn = kInf;
      for (int m = 0; m < points; ++m) {
        const double a = 2 * M_PI * m / points;
        if (std::cos(a) * (x0 - target_.x_m) + std::sin(a) * (y0 - target_.y_m) <= 0) continue;
        const double tn = leg(I[v], J[v], entry_i(a), entry_j(a), T[v] + H[v], true, D[v]);
        if (tn < best_tn) best_tn = tn, best_a = a;
      }
      if (!std::isfinite(best_tn)) continue;
      n = v + 1;
      k = v;
      I.resize(n + 1), J.resize(n + 1), H.resize(n + 1), T.resize(n + 1), D.resize(n);
      entry_angle = best_a;
      I[n] = entry_i(best_a);
      J[n] = entry_j(best_a);
      H[n] = 0;
      T[n] = best_tn;
    }
    for (double w = 1; !std::isfinite(T[k + 1]) && w <= std::max(opt_.wait_step_s, 1.0); w *= 2) {
      if (!can_delay(k, I[k], J[k], T[k], H[k] + w)) break;
      const double tw = reach(k, I[k], J[k], I[k + 1], J[k + 1], T[k] + H[k] + w);
      if (std::isfinite(tw)) H[k] += w, T[k + 1] = tw;
    }
    if (!std::isfinite(T[k + 1])) {
      const double ex = (I[k + 1] - I[k]) * g.dx_m, ey = (J[k + 1] - J[k]) * g.dy_m, L = std::hypot(ex, ey);
      if (!(L > 0)) return kInf;
      const double mi = 0.5 * (I[k] + I[k + 1]), mj = 0.5 * (J[k] + J[k + 1]);
      double best_t = kInf, best_mi = 0, best_mj = 0, best_tm = 0;
      for (double d = 1; d <= opt_.polish_spacing_m / 2; d *= 2)
        for (const double side : {1.0, -1.0}) {
          const double ci = mi - side * d * ey / L / g.dx_m, cj = mj + side * d * ex / L / g.dy_m;
          const double tm = leg(I[k], J[k], ci, cj, T[k] + H[k], false, D[k]);
          if (!std::isfinite(tm)) continue;
          const double te = leg(ci, cj, I[k + 1], J[k + 1], tm, k + 1 == n, D[k]);
          if (te < best_t) best_t = te, best_mi = ci, best_mj = cj, best_tm = tm;
        }
      if (!std::isfinite(best_t)) return kInf;
      I.insert(I.begin() + static_cast<long>(k) + 1, best_mi);
      J.insert(J.begin() + static_cast<long>(k) + 1, best_mj);
      T.insert(T.begin() + static_cast<long>(k) + 1, best_tm);
      D.insert(D.begin() + static_cast<long>(k) + 1, D[k]);
      H.insert(H.begin() + static_cast<long>(k) + 1, 0.0);
      ++n;
      T[k + 2] = best_t;
      ++k;  // the inserted vertex's edge is timed
    }
  }
  // Coordinate descent: each vertex in turn moved to where the vehicle reaches the next one
  // soonest, a hold shortened where that is sooner. Where the current is as strong as the
  // vehicle, reaching a vertex sooner may block an edge further on (the FIFO assumption fails):
  // a sweep that leaves the path infeasible is undone.
  struct State {
    std::vector<double> I, J, H, T;
    double entry_angle;
  };
  State kept{I, J, H, T, entry_angle};
  for (int level = 1; level <= opt_.polish_levels; ++level) {
    const double h = opt_.polish_spacing_m / std::ldexp(1.0, level);
    for (int sweep = 0; sweep < 8; ++sweep) {
      const double before = T[n];
      for (std::size_t k = 1; k < n; ++k) {
        // T[k] is current (set by the move before); T[k + 1] as the path stands, from it.
        double best_next = reach(k, I[k], J[k], I[k + 1], J[k + 1], depart(k, I[k], J[k], T[k]));
        double best_i = I[k], best_j = J[k], best_t = T[k], best_h = H[k];
        for (int m = 0; m < kMoves; ++m) {
          const double ci = I[k] + kDi[m] * h / g.dx_m, cj = J[k] + kDj[m] * h / g.dy_m;
          const double tc = reach(k - 1, I[k - 1], J[k - 1], ci, cj, T[k - 1] + H[k - 1]);
          const double tn = reach(k, ci, cj, I[k + 1], J[k + 1], depart(k, ci, cj, tc));
          if (tn < best_next - 1e-9) best_next = tn, best_i = ci, best_j = cj, best_t = tc;
        }
        const double hold = H[k];
        I[k] = best_i;
        J[k] = best_j;
        T[k] = best_t;
        for (const double shorter : {0.0, 0.5 * hold}) {
          if (!(hold > 0)) break;
          H[k] = shorter;
          const double tn = reach(k, I[k], J[k], I[k + 1], J[k + 1], depart(k, I[k], J[k], T[k]));
          if (tn < best_next - 1e-9) best_next = tn, best_h = shorter;
        }
        H[k] = best_h;
        T[k + 1] = best_next;
      }
      // The entry point, along the disc's edge.
      for (const double da : {h / target_.radius_m, -h / target_.radius_m}) try_entry(entry_angle + da);
      if (!std::isfinite(T[n])) {
        I = kept.I, J = kept.J, H = kept.H, T = kept.T, entry_angle = kept.entry_angle;
        break;
      }
      kept = {I, J, H, T, entry_angle};
      if (before - T[n] < 1e-3) break;
    }
  }
  path.clear();
  for (std::size_t k = 0; k <= n; ++k) {
    const double x = g.x0_m + I[k] * g.dx_m, y = g.y0_m + J[k] * g.dy_m;
    if (H[k] > 0) path.push_back({T[k], x, y});
    path.push_back({T[k] + H[k], x, y, k < n && D[k]});
  }
  return T[n];
}

std::vector<LeastTimeResult> ReferenceLeastTime::solve_all(const std::vector<LeastTimeQuery>& queries) const {
  std::vector<LeastTimeResult> out(queries.size());
  const long count = static_cast<long>(queries.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (long k = 0; k < count; ++k) out[k] = solve(queries[k]);
  return out;
}

std::vector<double> ReferenceLeastTime::least_times(const std::vector<LeastTimeQuery>& queries) const {
  const auto r = solve_all(queries);
  std::vector<double> s(r.size());
  for (std::size_t k = 0; k < r.size(); ++k) s[k] = r[k].seconds;
  return s;
}

}  // namespace tideplan::test
