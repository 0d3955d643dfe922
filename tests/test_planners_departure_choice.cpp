// The departure-time rules of docs/planners.md on hand-made series whose answers are known
// in closed form.
#include <catch2/catch.hpp>

#include <cmath>

#include "planners/departure_choice.hpp"

using namespace tideplan;

namespace {

std::vector<UtcSeconds> layers(int n, double step = 600) {
  std::vector<UtcSeconds> t(n);
  for (int k = 0; k < n; ++k) t[k] = 1000 + k * step;
  return t;
}
constexpr double kLimit = 1e6;
constexpr float kM = 2e6f;  // unreachable

}  // namespace

TEST_CASE("best departure: a parabola's vertex between layers is found exactly") {
  const auto t = layers(13);
  const double tstar = 1000 + 3.3 * 600;
  std::vector<float> v(13);
  for (int k = 0; k < 13; ++k) v[k] = static_cast<float>(2000 + 1e-4 * (t[k] - tstar) * (t[k] - tstar));
  const DepartureChoice c(t, {});
  const BestDeparture b = c.best(v.data(), 1, kLimit);
  REQUIRE(b.found);
  CHECK(b.time == Approx(tstar).margin(0.5));
  CHECK(b.value_s == Approx(2000).margin(0.01));
}

TEST_CASE("best departure: ties go to the earliest, an end of the window is not refined") {
  const auto t = layers(6);
  const DepartureChoice c(t, {});
  std::vector<float> flat(6, 500.0f);
  CHECK(c.best(flat.data(), 1, kLimit).time == t[0]);
  std::vector<float> two{900, 400, 700, 700, 400, 900};
  CHECK(c.best(two.data(), 1, kLimit).time < t[2]);
  std::vector<float> two_near{900, 400.9f, 900, 900, 400, 900};  // 0.9 s apart: a tie
  CHECK(c.best(two_near.data(), 1, kLimit).time == t[1]);
  std::vector<float> falling{900, 800, 700, 600, 500, 400};
  const BestDeparture b = c.best(falling.data(), 1, kLimit);
  CHECK(b.time == t[5]);
  CHECK(b.value_s == 400);
}

TEST_CASE("best departure: the tie tolerance is max(1 s, 1e-4 V)") {
  CHECK(departure_tie_tolerance_s(0) == 1.0);
  CHECK(departure_tie_tolerance_s(5000) == 1.0);
  CHECK(departure_tie_tolerance_s(30000) == Approx(3.0));
}

TEST_CASE("best departure: V constant but for noise under the tolerance: the earliest layer") {
  const auto t = layers(73);
  const DepartureChoice c(t, {});
  // 5000 s everywhere, with rounding-level noise of up to 0.9 s; the least value is late.
  std::vector<float> v(73);
  for (int k = 0; k < 73; ++k) v[k] = static_cast<float>(5000 + 0.4 * std::sin(1.7 * k) + 0.3 * std::cos(0.3 * k));
  v[70] = 4999.2f;  // the least
  v[0] = 5000.15f;  // 0.95 s above it: still a tie
  const BestDeparture b = c.best(v.data(), 1, kLimit);
  CHECK(b.time == t[0]);
  CHECK(b.value_s == Approx(5000.15).margin(1e-3));
}

TEST_CASE("best departure: a dip at the end of the reachable layers wins only beyond the tolerance") {
  // V = 5000 s up to the horizon front (layers 0..69 reachable, 70.. not; layer 69 is the
  // front and is not used). A dip in layer 68 of 0.8 s is a tie: the window start wins. A dip
  // of 3.2 s (the solver's bias before the front in the issue) is 3.2 x the tolerance
  // (max(1, 0.5) s) and is taken as a real minimum: a bias that size must be removed in the
  // solver (docs/planners.md), the tolerance only absorbs rounding-level noise.
  const auto t = layers(73);
  const DepartureChoice c(t, {});
  std::vector<float> v(73, 5000.0f);
  for (int k = 70; k < 73; ++k) v[k] = kM;
  v[69] = 4940;  // the front layer, biased low: never used
  v[68] = 4999.2f;
  BestDeparture b = c.best(v.data(), 1, kLimit);
  CHECK(b.time == t[0]);
  CHECK(b.value_s == 5000);
  v[68] = 4996.8f;
  b = c.best(v.data(), 1, kLimit);
  CHECK(b.time == t[68]);  // not refined: its later neighbour is the front
  CHECK(b.value_s == Approx(4996.8));
}

TEST_CASE("best departure: a slow fall of V does not chain ties back to the window start") {
  // V falls by 0.5 s per layer for 70 layers: each layer ties with its neighbours, but only
  // layers within 1 s of the least value (layer 69, 4965.5 s) tie with it: 67, 68, 69.
  const auto t = layers(70);
  const DepartureChoice c(t, {});
  std::vector<float> v(70);
  for (int k = 0; k < 70; ++k) v[k] = static_cast<float>(5000 - 0.5 * k);
  BestDeparture b = c.best(v.data(), 1, kLimit);
  CHECK(b.time == t[67]);
  CHECK(b.value_s == 4966.5);
  // The same fall into an interior minimum at layer 50 and a rise as slow: layers 48..52 tie
  // with it, 48 wins.
  for (int k = 51; k < 70; ++k) v[k] = static_cast<float>(v[50] + 0.5 * (k - 50));
  b = c.best(v.data(), 1, kLimit);
  CHECK(b.time == t[48]);
  CHECK(b.value_s == 4976);
  // A sharp rise after the fall: the parabola through layers 49..51 puts the least V 2.3 s
  // below layer 50, half a step before it, with nothing earlier within 1 s of it.
  for (int k = 51; k < 70; ++k) v[k] = static_cast<float>(v[50] + 20.0 * (k - 50));
  b = c.best(v.data(), 1, kLimit);
  CHECK(b.time == Approx(t[50] - 9.75 / 20.5 * 600));
  CHECK(b.value_s == Approx(4975 - 9.75 * 9.75 / (4 * 10.25)));
}

TEST_CASE("best departure: a real interior minimum is still refined, but never later than a tie") {
  const auto t = layers(9);  // 1000, 1600, ..., 5800
  const DepartureChoice c(t, {});
  // A sharp minimum between layers 3 and 4: the parabola's vertex, 36 s below layer 3.
  std::vector<float> sharp{5400, 5300, 5200, 5036, 5064, 5200, 5300, 5400, 5500};
  BestDeparture b = c.best(sharp.data(), 1, kLimit);
  // Through 5200, 5036, 5064: b = -68, c = 96, vertex at +0.354 step, V = 5036 - 12.04.
  CHECK(b.time == Approx(t[3] + 68.0 / 192 * 600));
  CHECK(b.value_s == Approx(5036 - 68.0 * 68 / (4 * 96)));
  // A flat bottom: the parabola's vertex is 0.27 step after layer 5 and only 0.09 s lower, a
  // tie: the layer wins, the refinement does not move t* later.
  std::vector<float> flat_bottom{5400, 5300, 5200, 5100, 5012, 5010, 5010.6f, 5200, 5300};
  b = c.best(flat_bottom.data(), 1, kLimit);
  CHECK(b.time == t[5]);
  CHECK(b.value_s == 5010);
  // Two equal layers between steep walls: the vertex half a step after the first is 11 s lower,
  // beyond the tolerance, so it is taken (a sharp minimum between layers, not a tie).
  std::vector<float> steep{5400, 5300, 5200, 5100, 5010, 5010.6f, 5100, 5200, 5300};
  b = c.best(steep.data(), 1, kLimit);
  CHECK(b.time == Approx(t[4] + 44.7 / 90.6 * 600));
  CHECK(b.value_s < 5000);
  // A vertex before its layer moves t* earlier.
  std::vector<float> early{5400, 5300, 5200, 5064, 5036, 5200, 5300, 5400, 5500};
  b = c.best(early.data(), 1, kLimit);
  CHECK(b.time == Approx(t[4] - 68.0 / 192 * 600));
  // An earlier layer within the tolerance of the least V wins; the tolerance is measured from
  // the refined minimum, so an earlier layer 0.5 s above the least layer but 12.5 s above
  // the vertex between layers does not tie with it.
  std::vector<float> earlier_tie{5400, 5036.5f, 5200, 5100, 5036, 5100, 5300, 5400, 5500};
  b = c.best(earlier_tie.data(), 1, kLimit);
  CHECK(b.time == t[1]);
  CHECK(b.value_s == 5036.5);
  std::vector<float> no_tie{5400, 5036.5f, 5200, 5200, 5036, 5064, 5300, 5400, 5500};
  b = c.best(no_tie.data(), 1, kLimit);
  CHECK(b.time == Approx(t[4] + 68.0 / 192 * 600));
}

TEST_CASE("best departure: allowed intervals, interpolated ends and unreachable layers") {
  const auto t = layers(7);  // 1000, 1600, ..., 4600
  std::vector<float> v{100, 200, 300, 400, 500, 600, 700};
  // Only [1900, 3000]: the best is the interval's start, V interpolated there.
  const DepartureChoice c(t, {{1900, 3000}});
  const BestDeparture b = c.best(v.data(), 1, kLimit);
  CHECK(b.time == 1900);
  CHECK(b.value_s == Approx(250));
  // Unreachable layers are never chosen; an interval wholly outside the window drops.
  std::vector<float> u{kM, kM, 300, 290, kM, 100, 100};
  const DepartureChoice all(t, {{0, 1e9}, {1e10, 2e10}});
  CHECK(all.best(u.data(), 1, kLimit).time == t[5]);
  // The last reachable layer before an unreachable one (the horizon's front) is not used.
  std::vector<float> front{500, 400, 300, kM, kM, kM, kM};
  CHECK(all.best(front.data(), 1, kLimit).time == t[1]);
  std::vector<float> none(7, kM);
  CHECK_FALSE(all.best(none.data(), 1, kLimit).found);
  CHECK(DepartureChoice(t, {{1e10, 2e10}}).empty());
}

TEST_CASE("best departure: ties within and across allowed intervals go to the earliest allowed time") {
  const auto t = layers(9);  // 1000, 1600, ..., 5800
  // Two intervals, [2300, 2900] (ends between layers) and [3700, 5000]; V flat at 5000 s.
  const DepartureChoice c(t, {{3700, 5000}, {2300, 2900}});
  std::vector<float> flat(9, 5000.0f);
  CHECK(c.best(flat.data(), 1, kLimit).time == 2300);
  // Lower by 0.8 s in the second interval: still a tie, the first interval's start wins.
  std::vector<float> v(9, 5000.0f);
  v[5] = v[6] = 4999.2f;
  BestDeparture b = c.best(v.data(), 1, kLimit);
  CHECK(b.time == 2300);
  CHECK(b.value_s == 5000);
  // Lower by 5 s: a real minimum. Layer 5 (4000) is the earliest of the two equal layers;
  // it is not refined (its later neighbour is equal: the parabola's vertex would be later,
  // and layer 5 ties with it).
  v[5] = v[6] = 4995;
  b = c.best(v.data(), 1, kLimit);
  CHECK(b.time == t[5]);
  CHECK(b.value_s == 4995);
  // Outside the allowed intervals nothing counts, however low.
  v[8] = 100;
  CHECK(c.best(v.data(), 1, kLimit).time == t[5]);
}

TEST_CASE("best departure: the window's last layer and the horizon front") {
  const auto t = layers(7);  // 1000 .. 4600, step 600
  // Horizon 6000 s: the last layer (4600) is used where 4600 + 600 + V <= 6000, V <= 800.
  const DepartureChoice c(t, {}, 6000);
  std::vector<float> v{900, 900, 900, 900, 900, 900, 780};
  CHECK(c.best(v.data(), 1, kLimit).time == t[6]);
  // V = 850 at the last layer: a departure one step later could not arrive, so the last layer
  // is the front, biased low by the solver; it is left out, as an interior front layer is.
  v[6] = 850;
  CHECK(c.best(v.data(), 1, kLimit).time == t[0]);
  // Without a horizon the last layer is used wherever it is reachable.
  CHECK(DepartureChoice(t, {}).best(v.data(), 1, kLimit).time == t[6]);
  // Only the last layer reachable, and it is the front: no departure.
  std::vector<float> only_last{kM, kM, kM, kM, kM, kM, 850};
  CHECK_FALSE(c.best(only_last.data(), 1, kLimit).found);
}

TEST_CASE("matching departure: linear root between layers, earliest root, least mismatch otherwise") {
  const auto t = layers(5);  // 1000 .. 3400
  // Arrival t + V = 1000 + 3000, 1600 + 2800, ... rises by 400 per step.
  std::vector<float> v{3000, 2800, 2600, 2400, 2200};
  const DepartureChoice c(t, {});
  MatchedDeparture m = c.matching(v.data(), 1, kLimit, 4600);
  REQUIRE(m.found);
  CHECK(m.time == Approx(1000 + 1.5 * 600));
  CHECK(m.residual_s == 0);
  m = c.matching(v.data(), 1, kLimit, 3000);  // too early for any departure
  CHECK(m.time == 1000);
  CHECK(m.residual_s == Approx(1000));
  m = c.matching(v.data(), 1, kLimit, 9000);  // later than any arrival
  CHECK(m.time == 3400);
  CHECK(m.residual_s == Approx(5600 - 9000));
  // Two crossings (the arrival dips): the earliest is taken.
  std::vector<float> dip{3000, 1800, 3000, 3000, 3000};  // arrivals 4000, 3400, 4600, 5200, 5800
  m = c.matching(dip.data(), 1, kLimit, 3700);
  CHECK(m.time == Approx(1000 + 0.5 * 600));
  // A gap of unreachable layers is not bridged by interpolation.
  std::vector<float> gap{3000, 2900, kM, 2400, 2200};  // arrivals 4000, (front), -, 4200, 4600
  m = c.matching(gap.data(), 1, kLimit, 4100);
  CHECK(m.time == 1000);
  CHECK(m.residual_s == Approx(-100));
}
