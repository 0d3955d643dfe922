#include "core/solver/target_refinement.hpp"

#include <algorithm>
#include <cmath>

#include "core/flow/flow_refinement.hpp"
#include "core/solver/semi_lagrangian_step.hpp"
#include "core/solver/target_approach.hpp"

namespace tideplan {

namespace {
// The core reaches this far beyond the flown approaches' reach: the paths of the nodes next to
// the disc swing out that far with the tide before they come back (the Sado job's worst, 500 m).
constexpr double kCoreBeyondReach_m = 500;

// The box's rim: wider than the longest internal step can carry the vehicle (top speed plus the
// strongest current), so that no foot point of the core lies outside the box.
double rim_m(const PlaneGrid& g, const MarchPlan& plan) {
  double longest = 0;
  for (std::size_t k = 0; k + 1 < plan.times.size(); ++k) longest = std::max(longest, plan.times[k] - plan.times[k + 1]);
  return (plan.cost.top_speed() + plan.vmax_mps) * longest + 2 * std::max(g.dx_m, g.dy_m);
}
}  // namespace

std::unique_ptr<TargetRefinement> TargetRefinement::make(const FlowField& flow, const MarchPlan& plan) {
  const SolverSettings& s = plan.settings;
  if (s.target_refinement <= 1 || s.approach_reach_m <= 0 || flow.times.size() < 2) return nullptr;
  const TargetApproach approach(flow, plan.target, plan.cost.top_speed(), nullptr, {}, plan.vmax_mps);
  if (!approach.strong_current(plan.times.back(), plan.times.front())) return nullptr;
  const PlaneGrid& g = flow.grid;
  const double half = plan.target.radius_m + s.approach_reach_m + kCoreBeyondReach_m + rim_m(g, plan);
  auto clamp_i = [&](double x) { return std::clamp(static_cast<int>(std::floor(g.fi(x))), 0, g.nx - 1); };
  auto clamp_j = [&](double y) { return std::clamp(static_cast<int>(std::floor(g.fj(y))), 0, g.ny - 1); };
  const int i0 = clamp_i(plan.target.x_m - half), i1 = std::min(clamp_i(plan.target.x_m + half) + 1, g.nx - 1);
  const int j0 = clamp_j(plan.target.y_m - half), j1 = std::min(clamp_j(plan.target.y_m + half) + 1, g.ny - 1);
  // A box holding a good part of the grid is no neighbourhood of the target: there the whole
  // grid wants to be finer (the regrid stage's resolution), not a second march beside it.
  const std::size_t box = static_cast<std::size_t>(i1 - i0 + 1) * (j1 - j0 + 1);
  if (i1 - i0 < 2 || j1 - j0 < 2 || 4 * box > g.size()) return nullptr;
  return std::make_unique<TargetRefinement>(flow, plan, i0, j0, i1, j1, s.target_refinement);
}

TargetRefinement::TargetRefinement(const FlowField& flow, const MarchPlan& plan, int i0, int j0, int i1, int j1,
                                   int factor)
    : flow_(refined_box(flow, i0, j0, i1, j1, factor)), plan_(plan) {
  // The approaches' steps in the main grid's metres (solver_settings.hpp).
  plan_.settings.approach_step_cells *= factor;
  plan_.cliff_cells = true;
  fine_ = std::make_unique<LayerMarch>(flow_, plan_);
  const PlaneGrid& g = flow.grid;
  const PlaneGrid& f = flow_.grid;
  const double rim = rim_m(g, plan);
  // The core: the box less its rim, except along the main grid's own edges, beyond which no
  // foot point lies in either grid.
  const double x_lo = i0 > 0 ? g.x(i0) + rim : g.x(0), x_hi = i1 < g.nx - 1 ? g.x(i1) - rim : g.x(g.nx - 1);
  const double y_lo = j0 > 0 ? g.y(j0) + rim : g.y(0), y_hi = j1 < g.ny - 1 ? g.y(j1) - rim : g.y(g.ny - 1);
  auto in_core = [&](double x, double y) { return x >= x_lo && x <= x_hi && y >= y_lo && y <= y_hi; };
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i)
      if (in_core(g.x(i), g.y(j))) core_.push_back({g.index(i, j), f.index((i - i0) * factor, (j - j0) * factor)});
  for (int j = 0; j < f.ny; ++j)
    for (int i = 0; i < f.nx; ++i)
      if (!in_core(f.x(i), f.y(j))) rim_.push_back(f.index(i, j));
}

void TargetRefinement::step(int k, LayerMarch& main) {
  fine_->step(k);
  std::vector<float>& coarse = main.now();
  std::vector<float>& fine = fine_->now();
  for (const Pair& p : core_)
    if (!main.in_target(p.main) && coarse[p.main] < semi_lagrangian::kInvalid && fine[p.fine] < semi_lagrangian::kInvalid)
      coarse[p.main] = fine[p.fine];
  const semi_lagrangian::Step s = main.sampler(k, coarse.data(), main.edge_now().data());
  const std::vector<float>& clearance = fine_->clearance_now();
  const PlaneGrid& f = flow_.grid;
  for (std::size_t q : rim_) {
    if (fine_->in_target(q) || !(clearance[q] > 0)) continue;
    const int i = static_cast<int>(q % f.nx), j = static_cast<int>(q / f.nx);
    fine[q] = semi_lagrangian::sample_later(s, f.x(i), f.y(j));
  }
}

}  // namespace tideplan
