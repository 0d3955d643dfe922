// The travel-depth solve: one backward march per depth (core/solver/layer_march.hpp), stepped in
// lockstep. After every step each depth's V may be lowered by changing depth there:
//   V_a(t, x) = min(W_a(t, x), min over b of [tau_ab + V_b(t + tau_ab, x + wbar tau_ab)]),
// W_a the march's own update, tau_ab the time of the climb or dive, during which the vehicle
// drifts with wbar, the mean of the two depths' currents at x. V_b(t + tau) is linear in time
// between the kept layers of depth b around it. The change is taken from the values before
// this step's changes: with change times that add up along the water column (|z_a - z_c| <=
// |z_a - z_b| + |z_b - z_c|) one change to the final depth is never worse than two.
#include "core/solver/depth_solver.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <memory>

#include "core/errors.hpp"
#include "core/solver/layer_march.hpp"

namespace tideplan {
namespace {

using namespace semi_lagrangian;

// V of one depth at the last few internal times, latest last: what a change of depth that
// lands later than t reads.
struct KeptValues {
  UtcSeconds t;
  std::vector<float> nodes, edges;
};

void check_depth_inputs(const std::vector<FlowField>& flows, const TravelDepths& depths,
                        const SolverSettings& settings) {
  depths.check();
  if (flows.size() != depths.count())
    throw InputError("travel depths: " + std::to_string(depths.count()) + " depths but " +
                     std::to_string(flows.size()) + " forecasts of the current");
  for (const FlowField& f : flows) {
    if (f.grid.nx != flows[0].grid.nx || f.grid.ny != flows[0].grid.ny || f.grid.x0_m != flows[0].grid.x0_m ||
        f.grid.y0_m != flows[0].grid.y0_m || f.grid.dx_m != flows[0].grid.dx_m || f.grid.dy_m != flows[0].grid.dy_m)
      throw InputError("travel depths: every depth's current must be on the same grid");
    if (f.times != flows[0].times) throw InputError("travel depths: every depth's current must have the same times");
  }
  if (flows.size() > 1 && (flows[0].times.size() < 2 || settings.terminal != TerminalCondition::unreachable))
    throw InputError("travel depths: a choice of depth needs a forecast with several times and the 'unreachable' "
                     "terminal condition");
}

}  // namespace

std::vector<ValueFunction> solve_depth_value_functions(const std::vector<FlowField>& flows, const TravelDepths& depths,
                                                       const TargetDisc& target, double speed_mps,
                                                       const DepartureWindow& window, const SolverSettings& settings,
                                                       const ProgressFn& progress, SolveReport* report,
                                                       std::vector<ValueFunction>* held) {
  check_depth_inputs(flows, depths, settings);
  if (flows.size() == 1) {
    std::vector<ValueFunction> one{solve_value_function(flows[0], target, speed_mps, window, settings, progress, report)};
    if (held) *held = one;
    return one;
  }
  double vmax = 0;
  for (const FlowField& f : flows) vmax = std::max(vmax, f.max_speed_mps());
  // One schedule for all depths: the step of the strongest current of any.
  const MarchPlan plan = march_plan(flows[0], target, RunningCost::minimum_time(speed_mps), window, settings, {}, vmax);
  const std::size_t K = flows.size();
  std::vector<std::unique_ptr<LayerMarch>> marches;
  for (const FlowField& f : flows) marches.push_back(std::make_unique<LayerMarch>(f, plan));
  std::vector<std::unique_ptr<LayerMarch>> holding;
  for (std::size_t k = 0; held && k < flows.size(); ++k) holding.push_back(std::make_unique<LayerMarch>(flows[k], plan));
  const int steps = marches[0]->steps();
  const PlaneGrid& g = flows[0].grid;
  double longest_change = 0;
  for (std::size_t a = 0; a < K; ++a)
    for (std::size_t b = 0; b < K; ++b) longest_change = std::max(longest_change, depths.change_time_s(a, b));

  // Each depth's V at the internal times a change may land on: from t to t + longest_change.
  std::vector<std::deque<KeptValues>> kept(K);
  for (std::size_t a = 0; a < K; ++a) kept[a].push_back({plan.times[0], marches[a]->later(), marches[a]->edge_later()});
  std::vector<std::vector<float>> own(K), own_edges(K);
  std::vector<std::vector<float>> u_at(K), v_at(K);  // each depth's current at t
  std::vector<std::vector<float>> landing(K), landing_edges(K);  // V_b at a change's landing time
  const std::size_t n = g.size();
  const int threads = settings.threads > 0 ? settings.threads : omp_get_max_threads();
  for (int k = 0; k < steps; ++k) {
    const UtcSeconds t = plan.times[k + 1];
    for (std::size_t a = 0; a < K; ++a) {
      marches[a]->step(k);
      own[a] = marches[a]->now();
      own_edges[a] = marches[a]->edge_now();
    }
    for (auto& h : holding) h->step(k);
    for (std::size_t a = 0; a < K; ++a)
      if (longest_change > 0) flows[a].currents_at(t, u_at[a], v_at[a]);
    for (std::size_t a = 0; a < K; ++a) {
      const std::vector<float>& u_a = u_at[a];
      const std::vector<float>& v_a = v_at[a];
      std::vector<float>& now = marches[a]->now();
      const std::vector<float>& clearance_a = marches[a]->clearance_now();
      std::vector<float>& edge_now = marches[a]->edge_now();
      for (std::size_t b = 0; b < K; ++b) {
        if (b == a) continue;
        const double tau = depths.change_time_s(a, b);
        const std::vector<float>& u_b = u_at[b];
        const std::vector<float>& v_b = v_at[b];
        // The landing layers: V_b at t (this step's own update) and at the kept times after it.
        const double land = t + tau;
        const float* v0 = own[b].data();
        const float* e0 = own_edges[b].data();
        const float* v1 = v0;
        const float* e1 = e0;
        double w1 = 0;  // weight of the later layer
        bool lands = tau == 0;  // before the horizon
        if (tau > 0) {
          UtcSeconds ta = t;
          for (const KeptValues& later : kept[b]) {  // ascending in time
            if (later.t >= land - 1e-9) {
              v1 = later.nodes.data();
              e1 = later.edges.data();
              w1 = later.t > ta ? (land - ta) / (later.t - ta) : 0;
              lands = true;
              break;
            }
            ta = later.t;
            v0 = later.nodes.data();
            e0 = later.edges.data();
          }
        }
        if (!lands) continue;
        // V_b at the landing time, linear between the two layers around it: one layer to sample.
        // Obstacles (+inf) and the disc's marks stay what they are.
        if (w1 > 0) {
          std::vector<float>& mixed = landing[b];
          mixed.resize(n);
#pragma omp parallel for schedule(static) num_threads(threads)
          for (std::size_t p = 0; p < n; ++p)
            mixed[p] = v0[p] < 0 || !(v1[p] < kInvalid) || !(v0[p] < kInvalid)
                           ? std::max(v0[p], v1[p])
                           : static_cast<float>((1 - w1) * v0[p] + w1 * v1[p]);
          std::vector<float>& mixed_edges = landing_edges[b];
          mixed_edges.resize(own_edges[b].size());
          for (std::size_t e = 0; e < mixed_edges.size(); ++e)
            mixed_edges[e] = !(e1[e] < kInvalid) || !(e0[e] < kInvalid) ? kInvalid
                                                                          : static_cast<float>((1 - w1) * e0[e] + w1 * e1[e]);
          v0 = mixed.data(), e0 = mixed_edges.data();
        }
        const Step s0 = marches[b]->sampler(k, v0, e0);
#pragma omp parallel for schedule(dynamic, 4) num_threads(threads)
        for (int j = 0; j < g.ny; ++j)
          for (int i = 0; i < g.nx; ++i) {
            const std::size_t p = g.index(i, j);
            // Not in the disc, nor where depth a is no water (too shallow for it).
            if (marches[a]->in_target(p) || !(clearance_a[p] > 0)) continue;
            float value;
            if (tau == 0) value = own[b][p];
            else {
              const double x = g.x(i) + 0.5 * (u_a[p] + u_b[p]) * tau, y = g.y(j) + 0.5 * (v_a[p] + v_b[p]) * tau;
              value = static_cast<float>(tau + sample_later(s0, x, y));
            }
            if (value >= 0 && value < now[p]) now[p] = value;
          }
        // A shore point changes depth where it is (its water end's drift would leave the bank),
        // on edges that depth a's shoreline crosses.
#pragma omp parallel for schedule(static, 4096) num_threads(threads)
        for (std::size_t e = 0; e < edge_now.size(); ++e) {
          // Depth b's value first: it is invalid on every edge b's shoreline does not cross (most
          // edges), and reading it needs no index arithmetic.
          const float a0 = e0[e];
          if (!(a0 < kInvalid) || a0 < 0) continue;
          std::size_t ea, eb;
          edge_nodes(g, e, ea, eb);
          if ((clearance_a[ea] > 0) == (clearance_a[eb] > 0)) continue;
          const float value = static_cast<float>(tau + a0);
          if (value < edge_now[e]) edge_now[e] = value;
        }
      }
    }
    // Holding the depth is one way the choice may go: where the held march came out lower (its
    // flown approaches keep seeds of their own, and the bicubic step is not monotone), its value
    // stands, so that choosing is never slower than holding.
    for (std::size_t a = 0; a < holding.size(); ++a) {
      std::vector<float>& now = marches[a]->now();
      const std::vector<float>& h = holding[a]->now();
      for (std::size_t p = 0; p < now.size(); ++p) now[p] = std::min(now[p], h[p]);
      std::vector<float>& edge_now = marches[a]->edge_now();
      const std::vector<float>& he = holding[a]->edge_now();
      for (std::size_t e = 0; e < edge_now.size(); ++e) edge_now[e] = std::min(edge_now[e], he[e]);
      holding[a]->finish(k);
    }
    for (std::size_t a = 0; a < K; ++a) {
      marches[a]->finish(k);
      if (longest_change > 0) {
        kept[a].push_front({t, marches[a]->later(), marches[a]->edge_later()});
        // Keep the layers back to the first at or beyond t + longest_change.
        while (kept[a].size() > 2 && kept[a][kept[a].size() - 2].t >= t + longest_change) kept[a].pop_back();
      }
    }
    if (progress) progress(double(k + 1) / steps);
  }
  if (report) {
    report->unreachable_s = plan.unreachable;
    report->internal_steps = steps;
    report->internal_step_s = steps > 0 ? (plan.times.front() - plan.times.back()) / steps : 0;
  }
  std::vector<ValueFunction> out;
  for (auto& m : marches) out.push_back(m->take());
  if (held) {
    held->clear();
    for (auto& h : holding) held->push_back(h->take());
  }
  return out;
}

}  // namespace tideplan
