// Still water, end to end: V from solve_value_function for a zero current, t* from
// DepartureChoice::best. Without a current V does not depend on the departure time wherever
// the horizon still lets the vehicle arrive, so every cell that can arrive from the window's
// start has t* = the window start (docs/planners.md, "Best departure t*(x)").
//
// 101 x 101 nodes at 100 m, target of radius 100 m in the middle, r = 1 m/s, a 12 h window
// every 10 min and a 1 h arrival margin: during the window's last hours the horizon front
// sweeps through the grid (at the last departure only cells within 3.7 km can arrive), so the
// front rule is exercised in some 5800 cells.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/solver/value_solver.hpp"
#include "planners/departure_choice.hpp"
#include "tests/support/fixtures.hpp"

using namespace tideplan;

namespace {

constexpr double kWindow = 12 * 3600.0, kStep = 600, kMargin = 3600;

ValueFunction still_water(const SolverSettings& settings) {
  std::vector<double> times;
  for (double t = 0; t <= kWindow + kMargin + 1e-9; t += kStep) times.push_back(t);
  const FlowField flow = test::uniform_flow(101, 101, 100.0, times, [](double) { return std::pair{0.0, 0.0}; });
  const DepartureWindow w = DepartureWindow::from_duration(0, kWindow, kStep, kMargin);
  return solve_value_function(flow, TargetDisc{5000, 5000, 100}, 1.0, w, settings);
}

struct Outcome {
  long can_arrive = 0;  // cells reachable at the window start
  long not_start = 0;   // of those, t* != window start
  long not_found = 0;   // of those, no t* at all
  long not_start_without_horizon = 0;
  // Over the layers DepartureChoice uses (reachable, next layer reachable, the last layer
  // only when one step later would still arrive): the extremes of V(t_k) - V(t_0), where.
  double lowest = 0, highest = 0;
  int lowest_layer = -1, lowest_i = -1, lowest_j = -1, highest_layer = -1;
  long cells_beyond_tolerance = 0;  // cells with some used layer below V(t_0) by more than it
  // Per layer: used values off V(t_0) by more than the tolerance, and of those how many
  // belong to paths that arrive before the last departure (t_k + V <= last departure).
  std::vector<long> off_count, off_arriving_in_window;
  std::vector<double> off_min, off_max;
  std::string str(const ValueFunction& V) const {
    std::ostringstream o;
    o << can_arrive << " cells can arrive from the window start; t* != start in " << not_start
      << " (no t* in " << not_found << "; " << not_start_without_horizon
      << " without the horizon's last-layer rule); " << cells_beyond_tolerance
      << " cells have a used layer below V(t0) by more than the tolerance; min over cells and used layers of "
         "V(t_k) - V(t_0) = "
      << lowest << " s (layer " << lowest_layer << ", t = " << (lowest_layer >= 0 ? V.departures[lowest_layer] : 0)
      << " s, cell (" << lowest_i << ", " << lowest_j << "), V(t0) = "
      << (lowest_i >= 0 ? V.at(0, lowest_i, lowest_j) : 0.0f) << " s); max = " << highest << " s (layer "
      << highest_layer << ")";
    for (std::size_t k = 0; k < off_count.size(); ++k)
      if (off_count[k])
        o << "\n  layer " << k << " (t = " << V.departures[k] << " s): " << off_count[k]
          << " cells off V(t0) by more than the tolerance, V(t_k) - V(t0) in [" << off_min[k] << ", " << off_max[k]
          << "] s; " << off_arriving_in_window[k] << " of them arrive before the last departure";
    return o.str();
  }
};

Outcome departures(const ValueFunction& V) {
  Outcome out;
  const std::size_t n = V.grid.size(), K = V.departures.size();
  const double limit = 0.5 * V.unreachable_s;
  const DepartureChoice choice(V.departures, {}, V.horizon_end), blind(V.departures, {});
  out.off_count.assign(K, 0);
  out.off_arriving_in_window.assign(K, 0);
  out.off_min.assign(K, 0);
  out.off_max.assign(K, 0);
  for (int j = 0; j < V.grid.ny; ++j)
    for (int i = 0; i < V.grid.nx; ++i) {
      const std::size_t p = V.grid.index(i, j);
      const double v0 = V.seconds[p];
      if (!(v0 < limit)) continue;
      ++out.can_arrive;
      const BestDeparture b = choice.best(&V.seconds[p], n, limit);
      if (!b.found) ++out.not_found;
      if (!b.found || b.time != V.departures.front()) ++out.not_start;
      if (blind.best(&V.seconds[p], n, limit).time != V.departures.front()) ++out.not_start_without_horizon;
      bool beyond = false;
      for (std::size_t k = 0; k < K; ++k) {
        const double v = V.seconds[k * n + p];
        const bool used = v < limit && (k + 1 < K ? V.seconds[(k + 1) * n + p] < limit
                                                  : V.departures[k] + kStep + v <= V.horizon_end);
        if (!used) continue;
        const double d = v - v0;
        if (d < -departure_tie_tolerance_s(v)) beyond = true;
        if (std::fabs(d) > departure_tie_tolerance_s(v)) {
          ++out.off_count[k];
          out.off_arriving_in_window[k] += V.departures[k] + v <= V.departures.back();
          out.off_min[k] = std::min(out.off_min[k], d);
          out.off_max[k] = std::max(out.off_max[k], d);
        }
        if (d < out.lowest) out.lowest = d, out.lowest_layer = static_cast<int>(k), out.lowest_i = i, out.lowest_j = j;
        if (d > out.highest) out.highest = d, out.highest_layer = static_cast<int>(k);
      }
      out.cells_beyond_tolerance += beyond;
    }
  return out;
}

}  // namespace

TEST_CASE("still water, default solver settings: t* is the window start in every cell that can arrive") {
  // The solver's automatic internal step is 300 s inside the window (the largest divisor of
  // the 600 s departure step moving at most 350 m) but 3600 / 11 = 327 s over the arrival
  // margin: V of departures whose paths end in the margin differs from V of earlier ones (by
  // -6.2 to +3.4 s on this grid with the solver of 2026-12-15, in 7172 cells; docs/planners.md).
  // That is a solver defect for the solver to fix; this test is not loosened for it.
  const ValueFunction V = still_water(SolverSettings{});
  const Outcome o = departures(V);
  WARN("default settings: " << o.str(V));
  CHECK(o.can_arrive == 10201);
  CHECK(o.not_found == 0);
  CHECK(o.cells_beyond_tolerance == 0);
  CHECK(o.not_start == 0);
}

TEST_CASE("still water, one internal step throughout: V constant in t, t* is the window start") {
  // 300 s divides both the departure step and the margin, so every path is marched with the
  // same step whatever its departure: V of the layers the choice uses (all but the last
  // reachable one before the horizon front) differ by rounding only.
  SolverSettings s;
  s.internal_step_s = 300;
  const ValueFunction V = still_water(s);
  const Outcome o = departures(V);
  WARN("internal step 300 s: " << o.str(V));
  CHECK(o.can_arrive == 10201);
  CHECK(o.not_found == 0);
  CHECK(o.cells_beyond_tolerance == 0);
  CHECK(o.lowest >= -departure_tie_tolerance_s(0));
  CHECK(o.highest <= departure_tie_tolerance_s(0));
  CHECK(o.not_start == 0);
}
