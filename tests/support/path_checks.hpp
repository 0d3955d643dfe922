#pragma once
// What every flown path must be, whatever flew it: points in time order from its departure to
// its arrival, the distance over ground never decreasing and ending at the path's length, the
// last point on the disc's edge.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/products/trajectories.hpp"
#include "core/target.hpp"

namespace tideplan::test {

inline void check_path_points(const Trajectory& t, const TargetDisc& target) {
  REQUIRE(t.points.size() >= 2);
  CHECK(t.points.front().time == t.departure);
  CHECK(t.points.back().time == t.arrival);
  for (std::size_t k = 1; k < t.points.size(); ++k) {
    CHECK(t.points[k].time > t.points[k - 1].time);
    CHECK(t.points[k].path_length_m >= t.points[k - 1].path_length_m);
  }
  CHECK(t.points.back().path_length_m == Approx(t.path_length_m).epsilon(1e-9));
  CHECK(std::hypot(t.points.back().x_m - target.x_m, t.points.back().y_m - target.y_m) ==
        Approx(target.radius_m).epsilon(1e-6));
}

}  // namespace tideplan::test
