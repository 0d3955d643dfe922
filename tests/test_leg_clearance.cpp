// A leg across a flat that floods or dries while the vehicle flies it: checked against the
// water clearance of the time the vehicle passes each point (core/flow/water_clearance.hpp,
// CurrentSampler::leg_is_clear), the same rule in the solver's steps and the planners' paths.
//
// The flat: a strip of nodes at x = 50 m across an 11 x 3 grid of 10 m cells, its clearance
// -5 m at one time and +5 m at the other, +5 m elsewhere. Bilinear in space and linear in time,
// the strip is dry between x = 45 and 55 m at the first time and shrinks to nothing exactly
// half-way, when its nodes' clearance reaches 0; a leg along the grid's middle row passes
// x = 50 m at a time it sets, so whether it is clear follows from that time alone.
#include <catch2/catch.hpp>

#include <vector>

#include "core/flow/current_sampler.hpp"
#include "core/flow/water_clearance.hpp"
#include "tests/support/fixtures.hpp"

using namespace tideplan;

namespace {

const PlaneGrid kGrid{11, 3, 0.0, 0.0, 10.0, 10.0};

// Clearance +5 m at every node, `flat` at the strip's nodes (i = 5).
std::vector<float> strip(float flat) {
  std::vector<float> c(kGrid.size(), 5.0f);
  for (int j = 0; j < kGrid.ny; ++j) c[kGrid.index(5, j)] = flat;
  return c;
}

}  // namespace

TEST_CASE("a leg onto a flooding flat is clear when the vehicle passes after it floods, not before") {
  const std::vector<float> dry = strip(-5), wet = strip(5);
  // From x = 0 at tau0 to x = 100 m at tau1: the strip is passed at (tau0 + tau1) / 2.
  auto leg = [&](const std::vector<float>& a, const std::vector<float>& b, double tau0, double tau1) {
    return leg_in_water_in_time(kGrid, a.data(), b.data(), 0, 10, tau0, 100, 10, tau1);
  };
  // Flooding: passed at 0.6 (the strip's nodes at +1 m) it is clear; at 0.4 (-1 m) it is not.
  CHECK(leg(dry, wet, 0.2, 1.0));
  CHECK_FALSE(leg(dry, wet, 0.0, 0.8));
  // Checked at its start alone the first leg would be refused, at its end the second allowed.
  const std::vector<float> at_start = strip(-3), at_end = strip(3);
  CHECK_FALSE(leg_in_water(kGrid, at_start.data(), 0, 10, 100, 10));
  CHECK(leg_in_water(kGrid, at_end.data(), 0, 10, 100, 10));
  // Drying: the same legs the other way round.
  CHECK_FALSE(leg(wet, dry, 0.2, 1.0));
  CHECK(leg(wet, dry, 0.0, 0.8));
  // A leg that stops short of the strip, or one layer given twice: the clearance of that layer.
  CHECK(leg_in_water_in_time(kGrid, dry.data(), wet.data(), 0, 10, 0.0, 40, 10, 0.1));
  CHECK_FALSE(leg_in_water_in_time(kGrid, dry.data(), dry.data(), 0, 10, 0.9, 100, 10, 1.0));
}

TEST_CASE("the current sampler checks a leg flown from t0 to t1 at the times it passes") {
  // The same flat in a flow file: dry at t = 0, wet at t = 600 s, linear between.
  FlowField flow = test::uniform_flow(kGrid.nx, kGrid.ny, 10.0, {0.0, 600.0}, [](double) { return std::pair{0.0, 0.0}; });
  const std::vector<float> dry = strip(-5), wet = strip(5);
  flow.clearance_m = dry;
  flow.clearance_m.insert(flow.clearance_m.end(), wet.begin(), wet.end());
  flow.flags_from_clearance();
  const CurrentSampler current(flow);
  CHECK(current.leg_is_clear(120, 600, 0, 10, 100, 10));       // passes at 360 s: +1 m
  CHECK_FALSE(current.leg_is_clear(0, 480, 0, 10, 100, 10));   // passes at 240 s: -1 m
  CHECK_FALSE(current.leg_is_clear(120, 0, 10, 100, 10));      // at 120 s alone: blocked
  CHECK(current.leg_is_clear(480, 480, 0, 10, 100, 10));       // at 480 s: +3 m everywhere
}
