// The solver's between-step helpers on several threads against a plain computation: the
// dilation of a mask (near obstacles, within reach of the reachable set) against the
// Chebyshev neighbourhood counted node by node, and the extension of V beyond the reachable set
// on two threads against one.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "core/grid/grid_masks.hpp"
#include "core/solver/reach_extension.hpp"

using namespace tideplan;

TEST_CASE("dilate_mask is the Chebyshev neighbourhood, on one thread or two", "[grid]") {
  std::mt19937 rng(7);
  for (const auto& [nx, ny] : {std::pair{1, 1}, std::pair{5, 3}, std::pair{70, 41}, std::pair{130, 67}}) {
    const PlaneGrid g{nx, ny, 0, 0, 100, 100};
    for (const double density : {0.0, 0.002, 0.05, 0.5}) {
      std::bernoulli_distribution hit(density);
      std::vector<std::uint8_t> in(g.size());
      for (auto& v : in) v = hit(rng) ? 1 + rng() % 3 : 0;  // any non-zero counts
      for (const int radius : {0, 1, 3, 16, 200}) {
        std::vector<std::uint8_t> expected(g.size(), 0);
        for (int j = 0; j < ny; ++j)
          for (int i = 0; i < nx; ++i)
            for (int b = std::max(0, j - radius); b <= std::min(ny - 1, j + radius); ++b)
              for (int a = std::max(0, i - radius); a <= std::min(nx - 1, i + radius); ++a)
                if (in[g.index(a, b)]) expected[g.index(i, j)] = 1;
        for (const int threads : {1, 2}) {
          std::vector<std::uint8_t> out;
          dilate_mask(g, in.data(), radius, out, threads);
          INFO(nx << " x " << ny << ", density " << density << ", radius " << radius << ", threads " << threads);
          CHECK(out == expected);
        }
      }
    }
  }
}

TEST_CASE("extend_beyond_reach gives the same values on two threads as on one", "[grid]") {
  const PlaneGrid g{90, 60, 0, 0, 50, 50};
  const float inf = std::numeric_limits<float>::infinity(), cap = 1200;  // 24 cells round (45, 30)
  std::vector<float> V(g.size());
  std::vector<std::uint8_t> reachable(g.size());
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const std::size_t p = g.index(i, j);
      const double d = std::hypot(i - 45.0, j - 30.0) * 50;
      V[p] = (i == 55 && j > 10 && j < 50) ? inf : static_cast<float>(d);  // a wall of land
      reachable[p] = V[p] < cap;
      if (!reachable[p] && V[p] < inf) V[p] = cap;
    }
  std::vector<float> one = V, two = V;
  extend_beyond_reach(g, one, reachable, cap, 0.5f, 3, 1);
  extend_beyond_reach(g, two, reachable, cap, 0.5f, 3, 2);
  CHECK(one == two);
  // Three rings beyond the edge were extended (above the cap there: V keeps rising outwards).
  long extended = 0;
  for (std::size_t p = 0; p < g.size(); ++p) extended += !reachable[p] && one[p] > cap && one[p] < inf;
  CHECK(extended > 300);  // of some 450 nodes in three rings round a circle of 24 cells
  for (std::size_t p = 0; p < g.size(); ++p)
    if (reachable[p]) REQUIRE(one[p] == V[p]);
}
