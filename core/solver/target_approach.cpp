#include "core/solver/target_approach.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>
#include <vector>

namespace tideplan {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDeg = std::numbers::pi / 180;
const std::vector<UtcSeconds> kNoTimes;

// Time marching forward through the forecast layers: the bracket of each time without a search.
class ForwardBracket {
 public:
  explicit ForwardBracket(const std::vector<UtcSeconds>& times) : times_(&times) {}
  FlowField::Bracket at(UtcSeconds t) {
    const std::vector<UtcSeconds>& T = *times_;
    if (T.size() == 1 || t <= T.front()) return {0, 0, 0.0};
    if (t >= T.back()) return {T.size() - 1, T.size() - 1, 0.0};
    if (k1_ == 0 || T[k1_ - 1] > t) k1_ = 1;  // first use, or a time behind the last
    while (T[k1_] <= t) ++k1_;
    return {k1_ - 1, k1_, (t - T[k1_ - 1]) / (T[k1_] - T[k1_ - 1])};
  }

 private:
  const std::vector<UtcSeconds>* times_;
  std::size_t k1_ = 0;
};

}  // namespace

ApproachOptions flown_approach_options(const SolverSettings& settings, double cost_rate) {
  ApproachOptions o;
  o.reach_m = settings.approach_reach_m;
  o.step_cells = settings.approach_step_cells;
  o.cost_rate = cost_rate;
  return o;
}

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

// One try: its cost into the disc, or +inf when it runs aground, leaves the grid, or cannot
// beat `limit` any more (its distance to the disc at the strongest current plus the disc's
// least value). `miss`: the closest it came to the disc's edge; `handed`: the least cost of
// handing over to a later layer on the way (+inf: none). A handover does not end the try nor
// lower its limit: the search ranks tries by the disc alone (best_cost). Stepped from outside,
// so that the search can fly several tries side by side (best_cost, scores_of).
class TargetApproach::Flight {
 public:
  Flight() = default;
  Flight(const TargetApproach& a, UtcSeconds t0, double x, double y, double theta0, double rate, double limit,
         const std::vector<LaterLayer>& later, std::vector<ApproachPoint>* path)
      : a_(&a), later_(&later), path_(path), bracket_(a.sampler_.flow().times), t0_(t0), t_(t0), x_(x), y_(y),
        limit_(limit), hx_(std::cos(theta0 * kDeg)), hy_(std::sin(theta0 * kDeg)),
        turn_c_(std::cos(rate * a.step_s_ * kDeg)), turn_s_(std::sin(rate * a.step_s_ * kDeg)) {}
  bool flying() const { return flying_; }
  double cost() const { return cost_; }
  double miss() const { return miss_; }
  double handed() const { return handed_; }
  UtcSeconds handed_t() const { return handed_t_; }
  // The flight ends at time t, its cost the time flown (a handover law's flight to its layer),
  // unless it enters the disc first; stopped() then says it did not.
  void stop_at(UtcSeconds t) { stop_ = t; }
  bool stopped() const { return stopped_; }

  // One integration step; false once the try has ended.
  bool step() { return start_step() && to_midpoint() && end_step(); }
  // The step in three parts, so that tries flown side by side can run each part for all of
  // them in turn (best_cost, scores_of): the parts of different tries are independent.
  bool start_step() {
    const TargetApproach& a = *a_;
    const ApproachOptions& opt = a.opt_;
    const double R = a.target_.radius_m;
    dx_ = x_ - a.target_.x_m, dy_ = y_ - a.target_.y_m, d2_ = dx_ * dx_ + dy_ * dy_;
    least_d2_ = std::min(least_d2_, d2_);
    const double elapsed = t_ - t0_;
    if (elapsed > opt.max_flight_s) return give_up();
    // The bound's test in squared distances, the square root only near it (within a part in
    // 10^6): the test decides exactly as on the gap itself.
    const double edge = ((limit_ - a.value_floor_) / opt.cost_rate - elapsed) * a.reach_speed_ + R;
    if (!(edge > 0 && d2_ < edge * edge * (1 - 1e-6)) &&
        opt.cost_rate * (elapsed + (std::sqrt(d2_) - R) / a.reach_speed_) + a.value_floor_ >= limit_)
      return give_up();
    double u, v;
    if (!a.sampler_.current(bracket_.at(t_), x_, y_, u, v)) return give_up();
    const double h = a.step_s_;
    xm_ = x_ + 0.5 * h * (u + a.r_ * hx_), ym_ = y_ + 0.5 * h * (v + a.r_ * hy_);
    return true;
  }
  bool to_midpoint() {
    const TargetApproach& a = *a_;
    const double h = a.step_s_;
    mid_ = bracket_.at(t_ + 0.5 * h);
    double um, vm;
    if (!a.sampler_.current(mid_, xm_, ym_, um, vm)) return give_up();
    mx_ = h * (um + a.r_ * hx_), my_ = h * (vm + a.r_ * hy_);
    return true;
  }
  bool end_step() {
    const TargetApproach& a = *a_;
    const ApproachOptions& opt = a.opt_;
    const double h = a.step_s_, R = a.target_.radius_m;
    const double dx = dx_, dy = dy_, d2 = d2_, mx = mx_, my = my_, xm = xm_, ym = ym_, elapsed = t_ - t0_;
    const FlowField::Bracket& mid = mid_;
    const double ex = dx + mx, ey = dy + my, move = std::sqrt(mx * mx + my * my);
    if (path_) path_->push_back({t_, x_, y_, hx_, hy_});
    // The clearance is a distance to the shore: after a check, the vehicle may move half of it
    // before the next (half, for the bilinear clearance and the tide moving the shore), and at
    // least every minute, as a drying flat's edge moves.
    free_m_ -= move, since_check_s_ += h;
    if (free_m_ <= 0 || since_check_s_ > 60) {
      const double c = a.sampler_.clearance(mid, xm, ym);
      if (!(c > 0)) return give_up();
      free_m_ = 0.5 * c - 0.5 * move, since_check_s_ = 0;
    }
    // A later layer's time within this step: hand over to it there.
    const std::vector<LaterLayer>& later = *later_;
    for (; next_layer_ < later.size() && later[next_layer_].t <= t_ + h; ++next_layer_) {
      const double f = std::clamp((later[next_layer_].t - t_) / h, 0.0, 1.0);
      const double cost =
          opt.cost_rate * (later[next_layer_].t - t0_) + a.handover_value(later[next_layer_], x_ + f * mx, y_ + f * my);
      if (cost < handed_) handed_ = cost, handed_t_ = later[next_layer_].t;
    }
    if (ex * ex + ey * ey <= R * R) {
      // Into the disc within this step: the entry along the straight move.
      const double A = mx * mx + my * my, B = dx * mx + dy * my, C = d2 - R * R;
      const double f = A > 0 ? std::clamp((-B - std::sqrt(std::max(0.0, B * B - A * C))) / A, 0.0, 1.0) : 1.0;
      const double tau = elapsed + f * h;
      const double g = a.target_value_ && *a.target_value_ ? std::max(0.0, (*a.target_value_)(t0_ + tau)) : 0.0;
      const double cost = opt.cost_rate * tau + g;
      if (!(cost < limit_)) return give_up();
      if (path_) path_->push_back({t0_ + tau, x_ + f * mx, y_ + f * my, hx_, hy_});
      cost_ = cost, miss_ = 0, flying_ = false;
      return false;
    }
    if (t_ + h >= stop_) {
      const double f = std::clamp((stop_ - t_) / h, 0.0, 1.0);
      if (path_) path_->push_back({stop_, x_ + f * mx, y_ + f * my, hx_, hy_});
      cost_ = opt.cost_rate * (stop_ - t0_), miss_ = 0, flying_ = false, stopped_ = true;
      return false;
    }
    x_ += mx, y_ += my, t_ += h;
    // The heading turns by the same angle every step: a fixed rotation, no trigonometry per step.
    const double nx = turn_c_ * hx_ - turn_s_ * hy_;
    hy_ = turn_s_ * hx_ + turn_c_ * hy_, hx_ = nx;
    return true;
  }

 private:
  bool give_up() {
    miss_ = std::sqrt(least_d2_) - a_->target_.radius_m, flying_ = false;
    return false;
  }
  const TargetApproach* a_ = nullptr;
  const std::vector<LaterLayer>* later_ = nullptr;
  std::vector<ApproachPoint>* path_ = nullptr;
  ForwardBracket bracket_{kNoTimes};
  UtcSeconds t0_ = 0, t_ = 0, stop_ = kInf, handed_t_ = 0;
  double x_ = 0, y_ = 0, limit_ = 0, hx_ = 1, hy_ = 0, turn_c_ = 1, turn_s_ = 0;
  double free_m_ = 0, since_check_s_ = 0, least_d2_ = kInf;
  double dx_ = 0, dy_ = 0, d2_ = 0, xm_ = 0, ym_ = 0, mx_ = 0, my_ = 0;  // within a step
  FlowField::Bracket mid_{};
  std::size_t next_layer_ = 0;
  bool flying_ = true, stopped_ = false;
  double cost_ = kInf, miss_ = kInf, handed_ = kInf;
};

double TargetApproach::fly(UtcSeconds t0, double x, double y, double theta0, double rate, double limit,
                           double& miss, const std::vector<LaterLayer>& later, double& handed,
                           UtcSeconds& handed_t) const {
  Flight f(*this, t0, x, y, theta0, rate, limit, later, nullptr);
  while (f.step()) {
  }
  miss = f.miss(), handed = f.handed(), handed_t = f.handed_t();
  return f.cost();
}

bool TargetApproach::path_of(UtcSeconds t, double x, double y, const ApproachLaw& law, double limit,
                             std::vector<ApproachPoint>& path, bool* handed_over) const {
  std::vector<ApproachPoint> flown;
  const std::vector<LaterLayer> none;
  Flight f(*this, t, x, y, law.theta0_deg, law.rate_deg_s, limit, none, &flown);
  if (law.hands_over) f.stop_at(law.handover_t);
  while (f.step()) {
  }
  if (!(f.cost() < kInf)) return false;
  path.insert(path.end(), flown.begin(), flown.end());
  if (handed_over) *handed_over = f.stopped();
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
                                 const std::vector<LaterLayer>& later, ApproachLaw* into_disc,
                                 double* into_disc_cost) const {
  constexpr double kMissed = 1e12;
  const double limit0 = std::min(bound, cap);
  double best = kInf, b0 = 0, b1 = 0;
  double handover = kInf, h0 = 0, h1 = 0;
  UtcSeconds handover_t = 0;
  // The limit a try flies to: the best so far once one has arrived.
  auto limit_now = [&] { return best < kMissed ? std::min(best, cap) : cap; };
  // The score of a try (cost, or kMissed + its closest approach), the best kept.
  auto keep = [&](double th, double rate, double c, double miss, double handed, UtcSeconds handed_t) {
    if (handed < handover) handover = handed, h0 = th, h1 = rate, handover_t = handed_t;
    const double score = c < kInf ? c : kMissed + miss;
    if (score < best) best = score, b0 = th, b1 = rate;
    return score;
  };
  // The scores of tries (theta0, rate), as flying them one after another gives them: flown
  // kLanes side by side, whose steps are independent, so the processor overlaps them (a step
  // is a chain of dependent interpolations), all to the limit of the first. A try whose limit
  // an earlier one lowered and that does not beat it is flown again alone to its own limit (a
  // lower limit cuts a try that does not beat it shorter, and its closest approach with it).
  std::array<Flight, kLanes> lanes;
  auto scores_of = [&](const Try* tries, std::size_t count, double* scores) {
    for (std::size_t s = 0; s < count; s += kLanes) {
      const std::size_t m = std::min(kLanes, count - s);
      const double limit = limit_now();
      for (std::size_t k = 0; k < m; ++k)
        lanes[k] = Flight(*this, t, x, y, tries[s + k].theta0, tries[s + k].rate, limit, later, nullptr);
      for (bool any = true; any;) {
        any = false;
        for (std::size_t k = 0; k < m; ++k)
          if (lanes[k].flying()) lanes[k].start_step();
        for (std::size_t k = 0; k < m; ++k)
          if (lanes[k].flying()) lanes[k].to_midpoint();
        for (std::size_t k = 0; k < m; ++k)
          if (lanes[k].flying()) any |= lanes[k].end_step();
      }
      for (std::size_t k = 0; k < m; ++k) {
        const Try& a = tries[s + k];
        double c = lanes[k].cost(), miss = lanes[k].miss(), handed = lanes[k].handed();
        UtcSeconds handed_t = lanes[k].handed_t();
        const double own = limit_now();
        if (own != limit && !(c < own * (1 - 1e-9)))
          c = fly(t, x, y, a.theta0, a.rate, own, miss, later, handed, handed_t);
        scores[s + k] = keep(a.theta0, a.rate, c, miss, handed, handed_t);
      }
    }
  };
  // A pattern search on (theta0, rate) from a start, halving its steps.
  auto pattern_search = [&](double s0, double s1, double score, double d0, double d1, int levels) {
    for (int level = 0; level < levels; ++level, d0 *= 0.5, d1 *= 0.5)
      for (bool moved = true; moved;) {
        moved = false;
        const Try around[4] = {{s0 + d0, s1}, {s0 - d0, s1}, {s0, s1 + d1}, {s0, s1 - d1}};
        double sc[4];
        scores_of(around, 4, sc);
        for (int k = 0; k < 4; ++k)
          if (sc[k] < score) score = sc[k], s0 = around[k].theta0, s1 = around[k].rate, moved = true;
      }
  };
  // Seeds first: the node's best law at the previous time is usually still near the best
  // (the current changes little in 10 min), and then a short pattern search from it, led by
  // near misses where the seed no longer arrives (the cone moves with the tide). The wide
  // pass runs only when asked (every few times).
  std::vector<Try> tries;
  for (const ApproachLaw& law : seeds)
    if (law.known) tries.push_back({law.theta0_deg, law.rate_deg_s});
  if (!wide && tries.empty()) return bound;
  std::vector<double> scores(std::max<std::size_t>(tries.size(), opt_.headings));
  scores_of(tries.data(), tries.size(), scores.data());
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
      tries.clear();
      for (int k = 0; k < opt_.headings; ++k) tries.push_back({360.0 * k / opt_.headings, rate});
      scores_of(tries.data(), tries.size(), scores.data());
      for (int k = 0; k < opt_.headings; ++k)
        if (scores[k] < s.score) s.score = scores[k], s.th = tries[k].theta0;
      if (s.score < kInf) starts.push_back(s);
    }
    std::sort(starts.begin(), starts.end(), [](const Start& a, const Start& b) { return a.score < b.score; });
    if (starts.size() > 2) starts.resize(2);
    for (const Start& s : starts) pattern_search(s.th, s.rate, s.score, 360.0 / opt_.headings, 0.5 * opt_.rate_deg_s, 6);
  }
  const bool hands_over = handover < best;
  if (hands_over && into_disc && best < limit0) *into_disc = {b0, b1, true}, *into_disc_cost = best;
  if (hands_over) best = handover, b0 = h0, b1 = h1;
  if (!(best < limit0)) return bound;
  if (found) *found = {b0, b1, true, hands_over, hands_over ? handover_t : 0};
  return best;
}

}  // namespace tideplan
