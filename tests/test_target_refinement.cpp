// The finer grid next to the target (core/solver/target_refinement.hpp): its flow is the main
// grid's field, only sampled finer, and it is marched only where the flown approaches run.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/flow/flow_refinement.hpp"
#include "core/solver/value_solver.hpp"
#include "tests/support/fixtures.hpp"

using namespace tideplan;
using namespace tideplan::test;

TEST_CASE("refined_box: the finer flow is the bilinear interpolant of the main grid's, clearance included") {
  FlowField flow = uniform_flow(12, 10, 100, {0.0, 3600.0}, [](double) { return std::pair{0.0, 0.0}; });
  flow.clearance_m.resize(flow.u_mps.size());
  for (std::size_t k = 0; k < flow.times.size(); ++k)
    for (int j = 0; j < flow.grid.ny; ++j)
      for (int i = 0; i < flow.grid.nx; ++i) {
        const std::size_t p = flow.at(k, i, j);
        flow.u_mps[p] = static_cast<float>(std::sin(0.7 * i) + 0.1 * j + k);  // no bilinear field
        flow.v_mps[p] = static_cast<float>(std::cos(0.3 * i * j));
        flow.clearance_m[p] = static_cast<float>(100.0 * (j - 4.5) + 20 * std::sin(double(i)));
      }
  flow.flags_from_clearance();
  const int i0 = 3, j0 = 2, i1 = 9, j1 = 7, factor = 3;
  const FlowField fine = refined_box(flow, i0, j0, i1, j1, factor);
  REQUIRE(fine.grid.nx == (i1 - i0) * factor + 1);
  REQUIRE(fine.grid.ny == (j1 - j0) * factor + 1);
  CHECK(fine.grid.dx_m == Approx(100.0 / factor));
  CHECK(fine.grid.x(0) == Approx(flow.grid.x(i0)));
  CHECK(fine.grid.y(fine.grid.ny - 1) == Approx(flow.grid.y(j1)));
  REQUIRE(fine.times == flow.times);
  int checked = 0;
  for (std::size_t k = 0; k < flow.times.size(); ++k)
    for (int j = 0; j < fine.grid.ny; ++j)
      for (int i = 0; i < fine.grid.nx; ++i) {
        // The main grid's bilinear value at the fine node, computed here from its four nodes.
        const double fi = i0 + double(i) / factor, fj = j0 + double(j) / factor;
        const int ci = std::min(static_cast<int>(std::floor(fi)), flow.grid.nx - 2);
        const int cj = std::min(static_cast<int>(std::floor(fj)), flow.grid.ny - 2);
        const double a = fi - ci, b = fj - cj;
        auto bilinear = [&](const std::vector<float>& f) {
          return (1 - a) * (1 - b) * f[flow.at(k, ci, cj)] + a * (1 - b) * f[flow.at(k, ci + 1, cj)] +
                 (1 - a) * b * f[flow.at(k, ci, cj + 1)] + a * b * f[flow.at(k, ci + 1, cj + 1)];
        };
        const std::size_t q = fine.at(k, i, j);
        CHECK(fine.u_mps[q] == Approx(bilinear(flow.u_mps)).margin(1e-5));
        CHECK(fine.v_mps[q] == Approx(bilinear(flow.v_mps)).margin(1e-5));
        CHECK(fine.clearance_m[q] == Approx(bilinear(flow.clearance_m)).margin(1e-3));
        CHECK(fine.obstacle[q] == (fine.clearance_m[q] <= 0));
        ++checked;
      }
  CHECK(checked == 2 * 19 * 16);
}

TEST_CASE("the finer grid next to the target: marched in a current stronger than the vehicle, not in a weaker one") {
  const TargetDisc disc{6000, 5000, 150};
  const DepartureWindow w = DepartureWindow::from_duration(0, 3600, 600, 6 * 3600);
  for (const double wx : {1.3, 0.6}) {
    const FlowField flow = uniform_flow(101, 101, 100, every(1800, 8 * 3600.0), [&](double) { return std::pair{wx, 0.0}; });
    SolveReport with, without;
    SolverSettings off;
    off.target_refinement = 1;
    const ValueFunction a = solve_value_function(flow, disc, 1.0, w, SolverSettings{}, {}, &with);
    const ValueFunction b = solve_value_function(flow, disc, 1.0, w, off, {}, &without);
    INFO("current " << wx << " m/s");
    CHECK(without.refined_nodes == 0);
    if (wx > 1) {
      // A box of the approaches' reach and 500 m more round the disc, a rim beyond, at 50 m.
      CHECK(with.refined_nodes > 3000);
      CHECK(with.refined_spacing_m == Approx(50.0));
      CHECK(a.seconds != b.seconds);
    } else {
      CHECK(with.refined_nodes == 0);
      CHECK(a.seconds == b.seconds);
    }
  }
}
