#include "core/solver/target_approach.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>
#include <vector>

namespace tideplan {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDeg = std::numbers::pi / 180;

// Time marching forward through the forecast layers: the bracket of each time without a search.
class ForwardBracket {
 public:
  explicit ForwardBracket(const std::vector<UtcSeconds>& times) : T_(times) {}
  FlowField::Bracket at(UtcSeconds t) {
    if (T_.size() == 1 || t <= T_.front()) return {0, 0, 0.0};
    if (t >= T_.back()) return {T_.size() - 1, T_.size() - 1, 0.0};
    if (k1_ == 0 || T_[k1_ - 1] > t) k1_ = 1;  // first use, or a time behind the last
    while (T_[k1_] <= t) ++k1_;
    return {k1_ - 1, k1_, (t - T_[k1_ - 1]) / (T_[k1_] - T_[k1_ - 1])};
  }

 private:
  const std::vector<UtcSeconds>& T_;
  std::size_t k1_ = 0;
};

}  // namespace

TargetApproach::TargetApproach(const FlowField& flow, const TargetDisc& target, double speed_mps,
                               const TargetValue* target_value, const ApproachOptions& options,
                               double max_speed_mps)
    : sampler_(flow), target_(target), r_(speed_mps), target_value_(target_value), opt_(options) {
  const PlaneGrid& g = flow.grid;
  reach_speed_ = speed_mps + (max_speed_mps >= 0 ? max_speed_mps : flow.max_speed_mps());
  step_s_ = opt_.step_cells * std::min(g.dx_m, g.dy_m) / reach_speed_;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const double d = target.distance_to_centre(g.x(i), g.y(j));
      if (d > target.radius_m && d <= target.radius_m + opt_.reach_m) nodes_.push_back(g.index(i, j));
    }
  std::vector<std::size_t> around;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i)
      if (target.distance_to_centre(g.x(i), g.y(j)) <= target.radius_m + opt_.reach_m + 1000) around.push_back(g.index(i, j));
  const std::size_t n = g.size();
  near_speed_.assign(flow.times.size(), 0.0f);
  for (std::size_t k = 0; k < flow.times.size(); ++k) {
    float s2 = 0;
    for (std::size_t p : around) {
      const float u = flow.u_mps[k * n + p], v = flow.v_mps[k * n + p];
      if (!flow.obstacle[k * n + p]) s2 = std::max(s2, u * u + v * v);
    }
    near_speed_[k] = std::sqrt(s2);
  }
  // Sampled every minute over the forecast, 1 % below the least sample (a stage's value is
  // smooth in the arrival time: the next stage's V and the survey's duration).
  if (target_value && *target_value && !flow.times.empty()) {
    double least = std::numeric_limits<double>::infinity();
    for (UtcSeconds t = flow.times.front(); t <= flow.times.back(); t += 60) least = std::min(least, (*target_value)(t));
    value_floor_ = std::isfinite(least) ? std::max(0.0, 0.99 * least) : 0.0;
  }
}

bool TargetApproach::strong_current(UtcSeconds t0, UtcSeconds t1) const {
  const std::vector<UtcSeconds>& T = sampler_.flow().times;
  const FlowField::Bracket a = sampler_.flow().bracket(t0), b = sampler_.flow().bracket(t1);
  for (std::size_t k = a.k0; k <= b.k1 && k < T.size(); ++k)
    if (near_speed_[k] >= opt_.min_current_ratio * r_) return true;
  return false;
}

// V of a later layer at (x, y): bilinear where the cell's corners are close enough for that
// (a spread of two cell diagonals at the vehicle's speed), the worst corner where they are
// not: across V's cliff a bilinear value would mix the near side into the far one and promise
// a time no path achieves. +inf where a corner cannot arrive.
double TargetApproach::handover_value(const LaterLayer& layer, double x, double y) const {
  const PlaneGrid& g = sampler_.flow().grid;
  const double fi = g.fi(x), fj = g.fj(y);
  if (!(fi >= 0 && fj >= 0 && fi <= g.nx - 1 && fj <= g.ny - 1)) return kInf;
  const int i0 = std::min(static_cast<int>(fi), g.nx - 2), j0 = std::min(static_cast<int>(fj), g.ny - 2);
  const double a = fi - i0, b = fj - j0;
  const std::size_t p = g.index(i0, j0), n = g.nx;
  const float c[4] = {layer.value[p], layer.value[p + 1], layer.value[p + n], layer.value[p + n + 1]};
  const float hi = std::max(std::max(c[0], c[1]), std::max(c[2], c[3]));
  const float lo = std::min(std::min(c[0], c[1]), std::min(c[2], c[3]));
  if (!(hi < layer.unreachable)) return kInf;
  if (hi - lo > opt_.cost_rate * 2 * std::hypot(g.dx_m, g.dy_m) / r_) return hi;
  return (1 - b) * ((1 - a) * c[0] + a * c[1]) + b * ((1 - a) * c[2] + a * c[3]);
}

// One try: cost of the path into the disc, or +inf when it runs aground, leaves the grid, or
// cannot beat `limit` any more (its distance to the disc at the strongest current plus the
// disc's least value). `miss`: the closest it came to the disc's edge; `handed`: the least
// cost of handing over to a later layer on the way (+inf: none). A handover does not end the
// try nor lower its limit: the search ranks tries by the disc alone (best_cost).
double TargetApproach::fly(UtcSeconds t0, double x, double y, double theta0, double rate, double limit,
                           double& miss, const std::vector<LaterLayer>& later, double& handed,
                           std::vector<ApproachPoint>* path) const {
  std::size_t next_layer = 0;
  handed = kInf;
  const double h = step_s_, R = target_.radius_m, R2 = R * R;
  ForwardBracket bracket(sampler_.flow().times);
  // The heading turns by the same angle every step: a fixed rotation, no trigonometry per step.
  double hx = std::cos(theta0 * kDeg), hy = std::sin(theta0 * kDeg);
  const double turn_c = std::cos(rate * h * kDeg), turn_s = std::sin(rate * h * kDeg);
  // The clearance is a distance to the shore: after a check, the vehicle may move half of it
  // before the next (half, for the bilinear clearance and the tide moving the shore), and at
  // least every minute, as a drying flat's edge moves.
  double free_m = 0, since_check_s = 0;
  double t = t0;
  miss = kInf;
  for (;;) {
    const double dx = x - target_.x_m, dy = y - target_.y_m, d2 = dx * dx + dy * dy;
    const double gap = std::sqrt(d2) - R;
    miss = std::min(miss, gap);
    if (opt_.cost_rate * ((t - t0) + gap / reach_speed_) + value_floor_ >= limit || t - t0 > opt_.max_flight_s)
      return kInf;
    double u, v, um, vm;
    if (!sampler_.current(bracket.at(t), x, y, u, v)) return kInf;
    const double xm = x + 0.5 * h * (u + r_ * hx), ym = y + 0.5 * h * (v + r_ * hy);
    const FlowField::Bracket mid = bracket.at(t + 0.5 * h);
    if (!sampler_.current(mid, xm, ym, um, vm)) return kInf;
    const double mx = h * (um + r_ * hx), my = h * (vm + r_ * hy);
    const double ex = dx + mx, ey = dy + my, move = std::sqrt(mx * mx + my * my);
    if (path) path->push_back({t, x, y, hx, hy});
    free_m -= move, since_check_s += h;
    if (free_m <= 0 || since_check_s > 60) {
      const double c = sampler_.clearance(mid, xm, ym);
      if (!(c > 0)) return kInf;
      free_m = 0.5 * c - 0.5 * move, since_check_s = 0;
    }
    // A later layer's time within this step: hand over to it there.
    for (; next_layer < later.size() && later[next_layer].t <= t + h; ++next_layer) {
      const double f = std::clamp((later[next_layer].t - t) / h, 0.0, 1.0);
      const double cost =
          opt_.cost_rate * (later[next_layer].t - t0) + handover_value(later[next_layer], x + f * mx, y + f * my);
      handed = std::min(handed, cost);
    }
    if (ex * ex + ey * ey <= R2) {
      // Into the disc within this step: the entry along the straight move.
      const double A = mx * mx + my * my, B = dx * mx + dy * my, C = d2 - R2;
      const double f = A > 0 ? std::clamp((-B - std::sqrt(std::max(0.0, B * B - A * C))) / A, 0.0, 1.0) : 1.0;
      const double tau = t - t0 + f * h;
      const double g = target_value_ && *target_value_ ? std::max(0.0, (*target_value_)(t0 + tau)) : 0.0;
      const double cost = opt_.cost_rate * tau + g;
      if (cost < limit) {
        miss = 0;
        if (path) path->push_back({t0 + tau, x + f * mx, y + f * my, hx, hy});
      }
      return cost < limit ? cost : kInf;
    }
    x += mx, y += my, t += h;
    const double nx = turn_c * hx - turn_s * hy;
    hy = turn_s * hx + turn_c * hy, hx = nx;
  }
}

bool TargetApproach::path_of(UtcSeconds t, double x, double y, const ApproachLaw& law, double limit,
                             std::vector<ApproachPoint>& path) const {
  std::vector<ApproachPoint> flown;
  double miss, handed;
  if (!(fly(t, x, y, law.theta0_deg, law.rate_deg_s, limit, miss, {}, handed, &flown) < kInf)) return false;
  path.insert(path.end(), flown.begin(), flown.end());
  return true;
}

// The search ranks a try that arrives by its cost and one that does not after all that do,
// by how close it came: where a current nearly as strong as the vehicle leaves a narrow cone
// of ground tracks into the disc (about 1 % of the family on the Sado grid), the near misses
// lead the pattern search to it, which no grid of tries affordable at every node finds. So
// that they can, a try is not cut short by the bound to beat until one has arrived (cut at the
// bound, a near miss is judged on its first part only, and the search went astray: V 7 % above
// the law the reference found next to the Sado target), and handovers to later layers are
// candidates beside the search, not ranks in it (their costs would make every try "arrive"
// and lead the search to the best handover nearby instead of the cone).
double TargetApproach::best_cost(UtcSeconds t, double x, double y, double bound, double cap,
                                 const std::vector<ApproachLaw>& seeds, bool wide, ApproachLaw* found,
                                 const std::vector<LaterLayer>& later) const {
  constexpr double kMissed = 1e12;
  const double limit0 = std::min(bound, cap);
  double best = kInf, b0 = 0, b1 = 0;
  double handover = kInf, h0 = 0, h1 = 0;
  // The score of a try (cost, or kMissed + its closest approach), the best kept.
  auto score_of = [&](double th, double rate) {
    double miss, handed;
    const double c = fly(t, x, y, th, rate, best < kMissed ? std::min(best, cap) : cap, miss, later, handed);
    if (handed < handover) handover = handed, h0 = th, h1 = rate;
    const double score = c < kInf ? c : kMissed + miss;
    if (score < best) best = score, b0 = th, b1 = rate;
    return score;
  };
  // A pattern search on (theta0, rate) from a start, halving its steps.
  auto pattern_search = [&](double s0, double s1, double score, double d0, double d1, int levels) {
    for (int level = 0; level < levels; ++level, d0 *= 0.5, d1 *= 0.5)
      for (bool moved = true; moved;) {
        moved = false;
        const double c0 = s0, c1 = s1;
        for (const auto& [a0, a1] : {std::pair{c0 + d0, c1}, {c0 - d0, c1}, {c0, c1 + d1}, {c0, c1 - d1}}) {
          const double sc = score_of(a0, a1);
          if (sc < score) score = sc, s0 = a0, s1 = a1, moved = true;
        }
      }
  };
  // Seeds first: the node's best law at the previous time is usually still near the best
  // (the current changes little in 10 min), and then a short pattern search from it, led by
  // near misses where the seed no longer arrives (the cone moves with the tide). The wide
  // pass runs only when asked (every few times).
  bool any_seed = false;
  for (const ApproachLaw& law : seeds)
    if (law.known) score_of(law.theta0_deg, law.rate_deg_s), any_seed = true;
  if (!wide && !any_seed) return bound;
  if (!wide) {
    if (best < kInf) pattern_search(b0, b1, best, 2.0, 0.02, 4);
  } else {
    // The pattern search from the best tries of the two best rates: from the best alone it
    // ended in a local optimum where two cones compete (the Sado target at 0.7 m/s, docs/solver.md).
    const double rates[] = {0.0, 0.5 * opt_.rate_deg_s, -0.5 * opt_.rate_deg_s, opt_.rate_deg_s, -opt_.rate_deg_s};
    struct Start { double score, th, rate; };
    std::vector<Start> starts;
    for (double rate : rates) {
      Start s{kInf, 0, rate};
      for (int k = 0; k < opt_.headings; ++k) {
        const double th = 360.0 * k / opt_.headings, sc = score_of(th, rate);
        if (sc < s.score) s.score = sc, s.th = th;
      }
      if (s.score < kInf) starts.push_back(s);
    }
    std::sort(starts.begin(), starts.end(), [](const Start& a, const Start& b) { return a.score < b.score; });
    if (starts.size() > 2) starts.resize(2);
    for (const Start& s : starts) pattern_search(s.th, s.rate, s.score, 360.0 / opt_.headings, 0.5 * opt_.rate_deg_s, 6);
  }
  if (handover < best) best = handover, b0 = h0, b1 = h1;
  if (!(best < limit0)) return bound;
  if (found) *found = {b0, b1, true};
  return best;
}

}  // namespace tideplan
