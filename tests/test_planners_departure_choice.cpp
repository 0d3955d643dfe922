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
  std::vector<float> falling{900, 800, 700, 600, 500, 400};
  const BestDeparture b = c.best(falling.data(), 1, kLimit);
  CHECK(b.time == t[5]);
  CHECK(b.value_s == 400);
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
