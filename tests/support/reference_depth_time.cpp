#include "tests/support/reference_depth_time.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <queue>

namespace tideplan::test {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Bracketing forecast layers of t and the later one's weight (held outside the span).
void bracket(const std::vector<double>& times, double t, std::size_t& k0, std::size_t& k1, double& w) {
  if (t <= times.front()) { k0 = k1 = 0, w = 0; return; }
  if (t >= times.back()) { k0 = k1 = times.size() - 1, w = 0; return; }
  k1 = static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin());
  k0 = k1 - 1;
  w = (t - times[k0]) / (times[k1] - times[k0]);
}

}  // namespace

ReferenceDepthTime::ReferenceDepthTime(const std::vector<const FlowField*>& flows, const TravelDepths& depths,
                                       const TargetDisc& target, double speed_mps, const DepthReferenceOptions& options)
    : flows_(flows), depths_(depths), target_(target), r_(speed_mps), opt_(options) {
  const PlaneGrid& g = flows_[0]->grid;
  for (const FlowField* f : flows_)
    for (std::size_t q = 0; q < f->u_mps.size(); ++q)
      if (f->clearance_m[q] > 0) vmax_ = std::max(vmax_, double(std::hypot(f->u_mps[q], f->v_mps[q])));
  for (int a = -opt_.K; a <= opt_.K; ++a)
    for (int b = -opt_.K; b <= opt_.K; ++b) {
      if ((a == 0 && b == 0) || std::gcd(std::abs(a), std::abs(b)) != 1) continue;
      const double dx = a * g.dx_m, dy = b * g.dy_m, L = std::hypot(dx, dy);
      const int legs = std::max(1, static_cast<int>(std::ceil(L / opt_.max_leg_m - 1e-9)));
      const int samples = std::max(1, static_cast<int>(std::ceil(L / legs / opt_.obstacle_step_m - 1e-9)));
      dirs_.push_back({a, b, dx / L, dy / L, L, legs, samples});
    }
}

ReferenceDepthTime::Sample ReferenceDepthTime::locate(std::size_t k, double fi, double fj, double t) const {
  const FlowField& f = *flows_[k];
  const PlaneGrid& g = f.grid;
  Sample s;
  if (fi < 0 || fj < 0 || fi > g.nx - 1 || fj > g.ny - 1) return s;
  const int i = std::min(static_cast<int>(fi), g.nx - 2), j = std::min(static_cast<int>(fj), g.ny - 2);
  const double a = fi - i, b = fj - j;
  std::size_t k0, k1;
  bracket(f.times, t, k0, k1, s.w);
  const std::size_t n = g.size();
  const std::size_t p[4] = {g.index(i, j), g.index(i + 1, j), g.index(i, j + 1), g.index(i + 1, j + 1)};
  const double wt[4] = {(1 - a) * (1 - b), a * (1 - b), (1 - a) * b, a * b};
  for (int c = 0; c < 4; ++c) s.q0[c] = k0 * n + p[c], s.q1[c] = k1 * n + p[c], s.weight[c] = wt[c];
  s.inside = true;
  return s;
}

bool ReferenceDepthTime::current(std::size_t k, double fi, double fj, double t, double& u, double& v) const {
  const FlowField& f = *flows_[k];
  const Sample s = locate(k, fi, fj, t);
  if (!s.inside) return false;
  double su = 0, sv = 0, sw = 0;
  for (int c = 0; c < 4; ++c) {
    // Water corners only: what a flow file holds at an obstacle node is not what the vehicle meets.
    if (!(s.at(f.clearance_m, c) > 0)) continue;
    su += s.weight[c] * s.at(f.u_mps, c);
    sv += s.weight[c] * s.at(f.v_mps, c);
    sw += s.weight[c];
  }
  if (!(sw > 0)) return false;
  u = su / sw, v = sv / sw;
  return true;
}

double ReferenceDepthTime::clearance(std::size_t k, double fi, double fj, double t) const {
  const Sample s = locate(k, fi, fj, t);
  if (!s.inside) return -1;
  double c = 0;
  for (int m = 0; m < 4; ++m) c += s.weight[m] * s.at(flows_[k]->clearance_m, m);
  return c;
}

double ReferenceDepthTime::crossing(std::size_t k, double fi0, double fj0, double fi1, double fj1, double ux, double uy,
                                    double length_m, int legs, int samples, double t, bool& entered) const {
  const PlaneGrid& g = flows_[k]->grid;
  entered = false;
  const double leg = length_m / legs;
  double time = 0;
  for (int m = 0; m < legs; ++m) {
    const double a0 = double(m) / legs, a1 = double(m + 1) / legs;
    const double mi = fi0 + (fi1 - fi0) * 0.5 * (a0 + a1), mj = fj0 + (fj1 - fj0) * 0.5 * (a0 + a1);
    // Ground speed at the leg's midpoint, first at its start time, then at its mid-time.
    double s = 0;
    for (int pass = 0; pass < 2; ++pass) {
      const double tm = t + time + (pass == 0 ? 0 : 0.5 * leg / s);
      double u, v;
      if (!current(k, mi, mj, tm, u, v)) return kInf;
      const double along = ux * u + uy * v, root = r_ * r_ - (u * u + v * v) + along * along;
      if (root < 0) return kInf;
      s = along + std::sqrt(root);
      if (!(s > 1e-6)) return kInf;
    }
    // The leg's points: obstacles where the vehicle passes them, the disc where it enters.
    const double xs = g.x(0) + (fi0 + (fi1 - fi0) * a0) * g.dx_m, ys = g.y(0) + (fj0 + (fj1 - fj0) * a0) * g.dy_m;
    const double dx = ux * leg, dy = uy * leg;
    const double cx = xs - target_.x_m, cy = ys - target_.y_m;
    const double B = 2 * (cx * dx + cy * dy), C = cx * cx + cy * cy - target_.radius_m * target_.radius_m;
    const double disc = B * B - 4 * leg * leg * C;
    double enter = kInf;
    if (disc >= 0) {
      const double f = (-B - std::sqrt(disc)) / (2 * leg * leg);
      if (f >= 0 && f <= 1) enter = f;
    }
    for (int q = 1; q <= samples; ++q) {
      const double f = double(q) / samples;
      if (f > enter) break;
      const double fi = fi0 + (fi1 - fi0) * (a0 + (a1 - a0) * f), fj = fj0 + (fj1 - fj0) * (a0 + (a1 - a0) * f);
      if (!(clearance(k, fi, fj, t + time + f * leg / s) > 0)) return kInf;
    }
    if (enter <= 1) {
      entered = true;
      return time + enter * leg / s;
    }
    time += leg / s;
  }
  return time;
}

double ReferenceDepthTime::least_time(double t0, int i0, int j0, std::size_t k0, double deadline) const {
  const PlaneGrid& g = flows_[0]->grid;
  const std::size_t n = g.size(), K = flows_.size();
  if (target_.contains(g.x(i0), g.y(j0))) return 0;
  if (!(clearance(k0, i0, j0, t0) > 0)) return kInf;
  std::vector<double> arrival(K * n, kInf);
  std::vector<std::uint8_t> settled(K * n, 0);
  struct Event {
    double key, t;
    std::size_t state;
    bool wait;  // a settled state's blocked edges tried again at t, not an arrival
    bool operator>(const Event& o) const { return key > o.key; }
  };
  std::priority_queue<Event, std::vector<Event>, std::greater<Event>> heap;
  auto bound = [&](std::size_t p) {
    const double d = std::hypot(g.x(static_cast<int>(p % g.nx)) - target_.x_m, g.y(static_cast<int>(p / g.nx)) - target_.y_m);
    return std::max(0.0, d - target_.radius_m) / (r_ + vmax_);
  };
  auto offer = [&](std::size_t s, double t) {
    if (t > deadline || settled[s] || !(t < arrival[s])) return;
    arrival[s] = t;
    heap.push({t + bound(s % n), t, s, false});
  };
  offer(k0 * n + g.index(i0, j0), t0);
  double best = kInf;
  const double reach = target_.radius_m + opt_.K * std::max(g.dx_m, g.dy_m);
  // Per settled state, the edges blocked when it was left (a bit per direction, and one per
  // depth to change to): a wait tries those again, where the vehicle can hold station.
  const std::size_t bits = dirs_.size() + K;
  std::vector<std::vector<bool>> blocked(K * n);
  while (!heap.empty()) {
    const Event e = heap.top();
    heap.pop();
    if (e.key >= best) break;  // no later state can arrive sooner (the bound is admissible)
    if (!e.wait) {
      if (settled[e.state] || e.t > arrival[e.state]) continue;
      settled[e.state] = 1;
      blocked[e.state].assign(bits, true);
    }
    std::vector<bool>& open = blocked[e.state];
    const std::size_t k = e.state / n, p = e.state % n;
    const int i = static_cast<int>(p % g.nx), j = static_cast<int>(p / g.nx);
    bool any_blocked = false;
    for (std::size_t m = 0; m < dirs_.size(); ++m) {
      if (!open[m]) continue;
      open[m] = false;
      const Direction& d = dirs_[m];
      const int i2 = i + d.a, j2 = j + d.b;
      if (i2 < 0 || j2 < 0 || i2 >= g.nx || j2 >= g.ny) continue;
      const std::size_t s2 = k * n + g.index(i2, j2);
      if (settled[s2]) continue;
      bool entered;
      const double T = crossing(k, i, j, i2, j2, d.ux, d.uy, d.length_m, d.legs, d.samples, e.t, entered);
      if (!std::isfinite(T)) {
        open[m] = true, any_blocked = true;
        continue;
      }
      if (entered) best = std::min(best, e.t + T);
      else offer(s2, e.t + T);
      // Slower than a wait plus the quickest crossing there can be: leaving later may pay.
      if (T > opt_.wait_step_s + d.length_m / (r_ + vmax_)) open[m] = true, any_blocked = true;
    }
    const double x = g.x(i), y = g.y(j);
    if (std::hypot(x - target_.x_m, y - target_.y_m) <= reach)
      for (int m = 0; m < opt_.disc_edge_points; ++m) {
        const double a = 2 * M_PI * m / opt_.disc_edge_points;
        const double bx = target_.x_m + target_.radius_m * std::cos(a), by = target_.y_m + target_.radius_m * std::sin(a);
        const double ex = bx - x, ey = by - y, L = std::hypot(ex, ey);
        if (!(L > 0) || (bx - target_.x_m) * (x - target_.x_m) + (by - target_.y_m) * (y - target_.y_m) <= 0) continue;
        const double over = 1 + 1e-3 * target_.radius_m / L;
        const int legs = std::max(1, static_cast<int>(std::ceil(L / opt_.max_leg_m - 1e-9)));
        const int samples = std::max(1, static_cast<int>(std::ceil(L / legs / opt_.obstacle_step_m - 1e-9)));
        bool entered;
        const double T = crossing(k, i, j, g.fi(x + over * ex), g.fj(y + over * ey), ex / L, ey / L, over * L, legs,
                                  samples, e.t, entered);
        if (entered && std::isfinite(T)) best = std::min(best, e.t + T);
      }
    for (std::size_t k2 = 0; opt_.change_depth && k2 < K; ++k2) {
      if (k2 == k || !open[dirs_.size() + k2]) continue;
      open[dirs_.size() + k2] = false;
      const double tau = depths_.change_time_s(k, k2);
      if (clearance(k2, i, j, e.t + tau) > 0) offer(k2 * n + p, e.t + tau);
      else open[dirs_.size() + k2] = true, any_blocked = true;
    }
    // Waiting: where the vehicle can hold station in water, the blocked and slow edges a step later.
    double u, v;
    const double t_wait = e.t + opt_.wait_step_s;
    if (any_blocked && opt_.wait_step_s > 0 && t_wait < std::min(best, deadline) && current(k, i, j, e.t, u, v) &&
        std::hypot(u, v) < r_ && clearance(k, i, j, t_wait) > 0)
      heap.push({t_wait + bound(p), t_wait, e.state, true});
  }
  return best <= deadline ? best - t0 : kInf;
}

}  // namespace tideplan::test
