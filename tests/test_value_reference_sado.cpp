// The solver's V on the real Sado job (scenarios/sado.yaml: synth-forecast, ingest, regrid,
// solve) against two independent references, at both speeds of value.nc (1.0 m/s, the main
// vehicle; 0.7 m/s, slow-auv of the free-time rendezvous), at water nodes of seven regions and
// six departures; and the physical lower bound V >= (distance to the disc) / (r + max |v|) at
// every node and departure.
//
// The references, both the times of feasible paths (upper bounds on the least time up to their
// discretisation) and sharing no code with the solver: the graph search of
// tests/support/reference_least_time.hpp on a graph three times as fine as the flow grid, in the
// field as the solver reads flow.nc, each path it finds then polished off the graph's headings
// (and the short ones searched again with a finer stencil);
// and, within 500 m of the disc's edge, the steering-law family of
// tests/support/reference_shooting.hpp, which finds the narrow way in where the
// current nearly equals the vehicle's speed. The better of the two is the reference.
//
// CHECKed, away from the target (the six other regions, where every plan starts and runs along
// banks and flats): at least 90 % of the samples within -0.5 % .. +1.0 % at each speed, none
// beyond +-3.5 %; of all the samples, 95 % within it. Everywhere: V at most 3 % below the reference where its path never met a
// current as strong as the vehicle (beyond that the graph's FIFO assumption may fail and it may
// be long, see reference_least_time.hpp), the lower bound, and the four rendezvous paths V steers
// arriving within 1 % of V, and of the paths V steers from every sample at least 95 % (1.0 m/s)
// and 94 % (0.7 m/s), none more than 15 % late, and from every fifth node at every sixth departure 99 %
// (1.0 m/s) and 98 % (0.7 m/s). Next to the target V at most 3 % (1.0 m/s) and 2 % (0.7 m/s)
// above the references, where the flood sweeps the vehicle past the disc (docs/solver.md). Where V
// comes out more than 2.5 % below a reference, that reference is searched again on a finer graph
// before it counts. And the band again against the best of the references and the path V steers
// from the sample (a feasible path too): 95 %, none beyond +-2.5 %. The tables go
// to stdout (and a summary by WARN); every comparison to <work>/reference_samples.csv.
//
// ("|v|>=r": reference paths that met a current at least as strong as the vehicle; "waited":
// reference paths that wait somewhere, e.g. for a flat to flood.)
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/clock.hpp"
#include "io/artefacts/flow_artefact.hpp"
#include "io/artefacts/maps_artefact.hpp"
#include "io/geo/projection.hpp"
#include "io/artefacts/value_artefact.hpp"
#include "planners/trajectory.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/reference_least_time.hpp"
#include "tests/support/reference_shooting.hpp"

using namespace tideplan;
using namespace tideplan::test;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct Region {
  std::string name;
  std::vector<std::pair<double, double>> anchors;  // lon, lat
};

// Anchors on the channel axes of synthetic/sado_estuary.cpp and in the open bay; each becomes the
// nearest node that is water through the whole window (or is dropped).
std::vector<Region> anchored_regions() {
  return {
      {"bay W of mouth", {{-8.975, 38.458}, {-8.962, 38.466}, {-8.955, 38.470}, {-8.945, 38.478}, {-8.960, 38.450},
                          {-8.940, 38.465}}},
      {"mouth", {{-8.930, 38.4840}, {-8.926, 38.4890}, {-8.922, 38.4940}, {-8.918, 38.4975}, {-8.915, 38.5005}}},
      {"north channel", {{-8.897, 38.5085}, {-8.887, 38.5092}, {-8.877, 38.5095}, {-8.862, 38.5035}, {-8.850, 38.4960}}},
      {"south channel", {{-8.896, 38.4975}, {-8.882, 38.4925}, {-8.870, 38.4855}, {-8.858, 38.4770}, {-8.846, 38.4690},
                         {-8.833, 38.4625}}},
      {"east of target", {{-8.785, 38.4575}, {-8.775, 38.4575}, {-8.765, 38.4573}, {-8.780, 38.4620}, {-8.770, 38.4530}}},
  };
}

struct Sample {
  std::string region;
  int i, j;
};

struct Comparison {
  std::string region;
  double rel;    // (V - ref) / ref
  bool strong;   // the reference path met |v| >= r
  bool waited;   // the reference path waits
};

struct Stats {
  std::size_t n = 0;
  double mean = 0, min = 0, max = 0;
  int in_band = 0, beyond = 0, strong = 0, waited = 0;
  void add(const Comparison& c) {
    ++n;
    mean += c.rel;
    min = n == 1 ? c.rel : std::min(min, c.rel);
    max = n == 1 ? c.rel : std::max(max, c.rel);
    in_band += c.rel >= -0.005 && c.rel <= 0.010;
    beyond += std::fabs(c.rel) > 0.025;
    strong += c.strong;
    waited += c.waited;
  }
  std::string row(const std::string& name) const {
    char line[200];
    std::snprintf(line, sizeof line, "  %-18s %4zu %+8.2f%% %+8.2f%% %+8.2f%% %7.0f%% %6d %7d %6d\n", name.c_str(), n,
                  n ? 100 * mean / n : 0.0, 100 * min, 100 * max, n ? 100.0 * in_band / n : 0.0, beyond, strong, waited);
    return line;
  }
};

std::string fmt(const char* f, double a) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, a);
  return buf;
}

}  // namespace

TEST_CASE("sado: the solver's V against two independent references, both speeds, and the lower bound",
          "[sado][reference][slow]") {
  const auto t_start = std::chrono::steady_clock::now();
  const auto work = temp_dir("sado-reference");
  const std::string scenario = std::string(TIDEPLAN_SOURCE_DIR) + "/scenarios/sado.yaml";
  const std::string common = "--scenario " + scenario + " --work-dir " + work.string();
  for (const std::string stage : {"synth-forecast", "ingest", "regrid", "solve", "derive"}) {
    const std::string extra = stage == "ingest" ? " --forecast " + (work / "synthetic" / "sado-map.nc").string() : "";
    const auto run = run_stage_exe("tideplan-" + stage, common + extra);
    INFO(stage << ": " << run.output);
    REQUIRE(run.status == 0);
  }
  const double chain_s = seconds_since(t_start);

  const FlowField flow = read_flow(work / "flow.nc");
  const ValueArtefact va = read_values(work / "value.nc");
  const ValueFunction* fast = va.for_speed(1.0);
  const ValueFunction* slow = va.for_speed(0.7);
  REQUIRE(fast != nullptr);
  REQUIRE(slow != nullptr);
  REQUIRE(fast->grid.same_as(flow.grid));
  const PlaneGrid& g = flow.grid;
  const TargetDisc& target = va.target;
  const std::size_t n = g.size();

  // Obstacle at node p at time t: the flow's clearance when it has one, else its flags in
  // either bracketing layer.
  auto dry_at = [&](std::size_t p, double t) {
    const FlowField::Bracket b = flow.bracket(t);
    if (!flow.clearance_m.empty())
      return (1 - b.w1) * flow.clearance_m[b.k0 * n + p] + b.w1 * flow.clearance_m[b.k1 * n + p] <= 0;
    return flow.obstacle[b.k0 * n + p] || (b.w1 > 0 && flow.obstacle[b.k1 * n + p]);
  };
  const double window_start = fast->departures.front();
  const double window_end = window_start + 12 * 3600.0;
  // Wet through the window; intertidal (dry at some time of it, wet at another).
  std::vector<std::uint8_t> always_wet(n, 1), sometimes_dry(n, 0), ever_wet(n, 0);
  for (std::size_t k = 0; k < flow.times.size(); ++k) {
    if (flow.times[k] < window_start - 600 || flow.times[k] > window_end + 600) continue;
    for (std::size_t p = 0; p < n; ++p) {
      const bool dry = dry_at(p, flow.times[k]);
      if (dry) always_wet[p] = 0;
      (dry ? sometimes_dry[p] : ever_wet[p]) = 1;
    }
  }

  // Sample nodes.
  const Projection proj(flow.crs_wkt.empty() ? std::string("EPSG:32629") : flow.crs_wkt);
  std::vector<Sample> samples;
  auto nearest_wet = [&](double x, double y, int& bi, int& bj) {
    double best = 1e300;
    const int ci = static_cast<int>(std::lround(g.fi(x))), cj = static_cast<int>(std::lround(g.fj(y)));
    for (int j = cj - 4; j <= cj + 4; ++j)
      for (int i = ci - 4; i <= ci + 4; ++i) {
        if (i < 0 || j < 0 || i >= g.nx || j >= g.ny || !always_wet[g.index(i, j)]) continue;
        const double d = std::hypot(g.x(i) - x, g.y(j) - y);
        if (d < best) best = d, bi = i, bj = j;
      }
    return best < 1e300;
  };
  auto add = [&](const std::string& region, int i, int j) {
    for (const Sample& s : samples)
      if (s.i == i && s.j == j) return;
    samples.push_back({region, i, j});
  };
  std::map<std::string, int> dropped;
  for (const Region& r : anchored_regions())
    for (auto [lon, lat] : r.anchors) {
      double x, y;
      proj.to_plane(lon, lat, x, y);
      int i = 0, j = 0;
      if (nearest_wet(x, y, i, j)) add(r.name, i, j);
      else ++dropped[r.name];
    }
  // Near the target: 100 to 400 m from the disc, six bearings.
  for (int k = 0; k < 6; ++k) {
    const double a = k * M_PI / 3 + 0.3, d = target.radius_m + 100 + 60 * k;
    int i = 0, j = 0;
    const bool found = nearest_wet(target.x_m + d * std::cos(a), target.y_m + d * std::sin(a), i, j);
    const double gap = found ? target.distance_to_centre(g.x(i), g.y(j)) - target.radius_m : -1;
    if (gap >= 100 && gap <= 400) add("near target", i, j);
    else ++dropped["near target"];
  }
  // Edge of the drying flats: wet through the window, next to a node that dries and floods
  // (intertidal) within two nodes; spread at least 1.5 km apart, at most six.
  {
    std::vector<std::pair<int, int>> picked;
    for (int j = 2; j < g.ny - 2 && picked.size() < 6; ++j)
      for (int i = 2; i < g.nx - 2 && picked.size() < 6; ++i) {
        if (!always_wet[g.index(i, j)]) continue;
        bool edge = false;
        for (int b = -2; b <= 2 && !edge; ++b)
          for (int a = -2; a <= 2 && !edge; ++a) {
            const std::size_t p = g.index(i + a, j + b);
            edge = sometimes_dry[p] && ever_wet[p];
          }
        if (!edge) continue;
        bool far = true;
        for (auto [pi, pj] : picked) far = far && std::hypot((pi - i) * g.dx_m, (pj - j) * g.dy_m) >= 1500;
        if (far) picked.push_back({i, j});
      }
    for (auto [i, j] : picked) add("drying-flat edge", i, j);
  }
  const std::vector<std::string> region_order = {"bay W of mouth", "mouth", "north channel", "south channel",
                                                 "drying-flat edge", "near target", "east of target"};

  // Departures 0, 1h10, 2h10, 3h30, 6h, 9h after the window start (departure layers).
  const std::vector<double> offsets_s = {0, 4200, 7800, 12600, 21600, 32400};
  std::vector<std::size_t> layers;
  for (double o : offsets_s) {
    const auto it = std::find_if(fast->departures.begin(), fast->departures.end(),
                                 [&](double t) { return std::fabs(t - window_start - o) < 1; });
    REQUIRE(it != fast->departures.end());
    layers.push_back(static_cast<std::size_t>(it - fast->departures.begin()));
  }

  ReferenceOptions opt;
  opt.K = 5;
  // Paths within a sixth of a cell of a bank. Twice as fine, the graph's paths kept a quarter
  // cell off and came out 0.3 to 0.5 % long along banks (V 84 % in band instead of 91 %).
  opt.refine = 3;
  opt.water_only_currents = false;    // the field as the solver reads flow.nc
  opt.max_time_s = fast->horizon_end - window_start;
  // Each path found polished off the graph's headings (reference_least_time.hpp): in currents
  // as strong as the vehicle the graph's paths were long, which hid V's errors above them and
  // made V look low where it was not (2026-12-21: 427 of 456 paths shorter, by up to 9.5 %; 432
  // once the polish kept waits and drifting pieces and got round a blocked last edge).
  opt.polish_levels = 5;
  const auto t_ref = std::chrono::steady_clock::now();
  std::string tables;
  std::size_t total = 0, within_total = 0;
  int beyond_total = 0;
  long settled_total = 0;
  int shot_better = 0, polished = 0, finer_tried = 0, finer_better = 0, finest_tried = 0, finest_better = 0;
  double polish_most = 0;  // the largest share the polish took off a path's time
  std::FILE* csv = std::fopen((work / "reference_samples.csv").string().c_str(), "w");
  REQUIRE(csv != nullptr);
  std::fprintf(csv, "region,i,j,x_m,y_m,speed_mps,departure_offset_s,V_s,ref_s,rel,gap_to_disc_m,settled,"
                    "max_current_ratio,waited\n");
  std::map<const ValueFunction*, std::vector<LeastTimeQuery>> starts;  // every sample's (t0, x0, y0)
  // Each sample's V and reference (NaN where they are not compared), in the order of `starts`.
  std::map<const ValueFunction*, std::vector<std::pair<double, double>>> compared;
  for (const ValueFunction* V : {fast, slow}) {
    const ReferenceLeastTime ref(flow, target, V->speed_mps, opt);
    std::vector<LeastTimeQuery> q;
    std::vector<std::pair<std::size_t, std::size_t>> what;  // (sample, departure layer)
    int skipped_dry = 0, ref_unreachable = 0, solver_unreachable = 0;
    for (std::size_t s = 0; s < samples.size(); ++s)
      for (std::size_t k : layers) {
        if (dry_at(g.index(samples[s].i, samples[s].j), V->departures[k])) {
          ++skipped_dry;
          continue;
        }
        q.push_back({V->departures[k], g.x(samples[s].i), g.y(samples[s].j), V->horizon_end});
        what.push_back({s, k});
      }
    auto res = ref.solve_all(q);
    for (const LeastTimeResult& r : res)
      if (r.seconds < r.graph_seconds) ++polished, polish_most = std::max(polish_most, 1 - r.seconds / r.graph_seconds);
    // Where the search is cheap (short paths, fewer than 5000 nodes settled: about 30 % of the
    // samples and 1 % of the search's work), once more with the finer stencil (K = 8, 176
    // headings), and the better of the two (both feasible paths). With K = 8 for every sample
    // the reference took another 0.4 to 0.7 % off at some long paths east of the target at
    // 0.7 m/s, but the search costs 3.4 times as much (2026-12-21).
    // The queries `which` picks searched again with `options`, the better of each pair kept
    // (both feasible paths); counts what was tried and what came shorter.
    auto search_again = [&](const ReferenceOptions& options, auto which, int& tried, int& better) {
      const ReferenceLeastTime again(flow, target, V->speed_mps, options);
      std::vector<LeastTimeQuery> picked_q;
      std::vector<std::size_t> picked_m;
      for (std::size_t m = 0; m < q.size(); ++m)
        if (which(m)) picked_q.push_back(q[m]), picked_m.push_back(m);
      const std::vector<LeastTimeResult> second = again.solve_all(picked_q);
      for (std::size_t z = 0; z < picked_m.size(); ++z) {
        LeastTimeResult& r = res[picked_m[z]];
        r.settled += second[z].settled;
        if (second[z].seconds < r.seconds) {
          r.seconds = second[z].seconds;
          r.max_current_ratio = second[z].max_current_ratio;
          r.waited = second[z].waited;
          ++better;
        }
      }
      tried += static_cast<int>(picked_m.size());
    };
    ReferenceOptions fine_opt = opt;
    fine_opt.K = 8;
    search_again(fine_opt, [&](std::size_t m) { return res[m].settled < 5000; }, finer_tried, finer_better);
    starts[V] = q;
    // Next to the target the graph's straight edges miss the narrow cone of ground tracks a
    // current as strong as the vehicle leaves open: there the steering-law family too, and the
    // better of the two (both are feasible paths).
    const ShootingReference shooting(flow, target, V->speed_mps);
    std::vector<std::array<double, 3>> near_q;
    std::vector<std::size_t> near_m;
    for (std::size_t m = 0; m < q.size(); ++m)
      if (target.distance_to_centre(q[m].x, q[m].y) < target.radius_m + 500) {
        near_q.push_back({q[m].t0, q[m].x, q[m].y});
        near_m.push_back(m);
      }
    const std::vector<double> shot = shooting.least_times(near_q);
    for (std::size_t z = 0; z < near_m.size(); ++z)
      if (shot[z] < res[near_m[z]].seconds) {
        res[near_m[z]].seconds = shot[z];
        res[near_m[z]].max_current_ratio = 0;  // not known along the steering law's path
        ++shot_better;
      }
    // Before V is called more than 2.5 % short of a reference, that reference is searched again
    // on a graph eight times as fine as the flow grid (12.5 m), and the better of the two
    // counts: where the vehicle is swept past the disc and crawls back along a bank the graph
    // converges slowly (at (150, 31), 0.7 m/s, +3h30: 4613 s at 33 m, 4563 s at 20 m, 4557 s at
    // 17 m, 4525 s at 12.5 m; the path V steers, 4452 s; east of the target at (179, 30), +0:
    // 9401 s at 33 m, 9161 s at 17 m, V 9150 s). Only there: elsewhere a finer reference could
    // only confirm V's verdict or move V up, never into the band from below (2026-12-24: 2
    // samples, 35 s).
    ReferenceOptions finest_opt = opt;
    finest_opt.refine = 8;
    search_again(
        finest_opt,
        [&](std::size_t m) {
          const double v = V->at(what[m].second, samples[what[m].first].i, samples[what[m].first].j);
          return std::isfinite(res[m].seconds) && v < (1 - 0.025) * res[m].seconds;
        },
        finest_tried, finest_better);
    std::vector<Comparison> cmp;
    compared[V].assign(q.size(), {NAN, NAN});
    for (std::size_t m = 0; m < q.size(); ++m) {
      const Sample& s = samples[what[m].first];
      settled_total += res[m].settled;
      const float v = V->at(what[m].second, s.i, s.j);
      const double r = res[m].seconds;
      std::fprintf(csv, "%s,%d,%d,%.1f,%.1f,%.2f,%.0f,%.2f,%.2f,%.6f,%.1f,%ld,%.3f,%d\n", s.region.c_str(), s.i, s.j,
                   g.x(s.i), g.y(s.j), V->speed_mps, V->departures[what[m].second] - window_start, double(v), r,
                   std::isfinite(r) && r > 0 ? (v - r) / r : 0.0,
                   target.distance_to_centre(g.x(s.i), g.y(s.j)) - target.radius_m, res[m].settled,
                   res[m].max_current_ratio, res[m].waited ? 1 : 0);
      if (!std::isfinite(r)) {
        ++ref_unreachable;
        continue;
      }
      if (!V->reachable(v)) {
        ++solver_unreachable;
        continue;
      }
      if (r <= 0) continue;
      cmp.push_back({s.region, (v - r) / r, res[m].max_current_ratio >= 1, res[m].waited});
      compared[V][m] = {v, r};
    }
    char head[300];
    std::snprintf(head, sizeof head,
                  "\nr = %.1f m/s, reference K = %d (%d headings); rel = (V - ref) / ref; band -0.5 %%..+1.0 %%\n"
                  "  %-18s %4s %9s %9s %9s %8s %6s %7s %6s\n",
                  V->speed_mps, opt.K, ref.headings(), "region", "n", "mean", "min", "max", "in band", ">2.5%", "|v|>=r",
                  "waited");
    tables += head;
    Stats all, trusted, away;
    for (const std::string& name : region_order) {
      Stats st;
      for (const Comparison& c : cmp)
        if (c.region == name) st.add(c);
      tables += st.row(name);
    }
    double trusted_lowest = 0, near_lowest = 0, near_highest = 0;
    for (const Comparison& c : cmp) {
      all.add(c);
      if (!c.strong) trusted.add(c), trusted_lowest = std::min(trusted_lowest, c.rel);
      if (c.region != "near target") away.add(c);
      else near_lowest = std::min(near_lowest, c.rel), near_highest = std::max(near_highest, c.rel);
    }
    tables += all.row("all");
    tables += trusted.row("all, |v| < r");
    tables += away.row("away from target");
    tables += "  (" + std::to_string(skipped_dry) + " dry at departure, " + std::to_string(ref_unreachable) +
              " unreachable for the reference, " + std::to_string(solver_unreachable) + " for the solver)\n";
    beyond_total += all.beyond;
    within_total += all.in_band;
    total += all.n;
    INFO("speed " << V->speed_mps);
    CHECK(solver_unreachable == 0);
    CHECK(ref_unreachable == 0);
    CHECK(away.in_band >= 0.90 * away.n);  // 100 % and 97 % on 2026-12-24 (99 % and 95 % on 2026-12-21)
    CHECK(std::max(std::fabs(away.min), std::fabs(away.max)) <= 0.035);
    CHECK(trusted_lowest >= -0.03);
    CHECK(near_lowest >= -0.10);
    // Next to the disc, with the flown approaches (core/solver/target_approach.hpp) and the finer
    // grid there (core/solver/target_refinement.hpp): +2.6 % and +1.1 % at worst (2026-12-24;
    // +2.5 % and +8.5 % at 100 m alone, 2026-12-21, against the polished reference, which found
    // paths the graph had not: 1769 s where the graph's took 1821 s, 2540 s where it took 2599 s;
    // docs/solver.md), against +15 % and +20 % by the march alone.
    CHECK(near_highest <= (V->speed_mps > 0.9 ? 0.03 : 0.02));
  }
  std::fclose(csv);

  // North of the disc, where V's cliff lies within the 4 x 4 nodes of cells that are smooth
  // themselves, at every departure from +2h10 to +3h20 (1.0 m/s), against the steering-law
  // reference: no sample above sits there, and Catmull-Rom's cubic across the cliff made V 4 to
  // 19 % short of it ((146, 34) at +3h20: 254.9 s against 299.0 s; docs/solver.md, "A finer grid
  // next to the target"). With the monotone cubic next to the disc -0.0 .. +1.8 % (2026-12-25;
  // the longest at (145, 36), where the cubic's undershoot had been offsetting the march's excess).
  std::string north_line;
  {
    const ShootingReference shooting(flow, target, fast->speed_mps);
    std::vector<std::array<double, 3>> q;
    struct NodeDeparture {
      int i, j;
      std::size_t k;  // departure layer
    };
    std::vector<NodeDeparture> what;
    for (auto [east, north_m] : {std::pair{-200.0, 400.0}, {-200.0, 500.0}, {-300.0, 700.0}, {-400.0, 700.0}}) {
      int i = 0, j = 0;
      REQUIRE(nearest_wet(target.x_m + east, target.y_m + north_m, i, j));
      for (std::size_t k = 0; k < fast->departures.size(); ++k) {
        const double offset = fast->departures[k] - window_start;
        if (offset < 7800 - 1 || offset > 12000 + 1) continue;
        q.push_back({fast->departures[k], g.x(i), g.y(j)});
        what.push_back({i, j, k});
      }
    }
    REQUIRE(q.size() == 32);
    const std::vector<double> shot = shooting.least_times(q);
    double lowest = 0, highest = 0;
    for (std::size_t m = 0; m < q.size(); ++m) {
      const auto [i, j, k] = what[m];
      const double v = fast->at(k, i, j);
      INFO("node (" << i << ", " << j << ") at +" << (fast->departures[k] - window_start) / 60 << " min: V " << v
                    << " s, reference " << shot[m] << " s");
      REQUIRE(std::isfinite(shot[m]));
      const double rel = (v - shot[m]) / shot[m];
      lowest = std::min(lowest, rel), highest = std::max(highest, rel);
      CHECK(rel >= -0.01);
      CHECK(rel <= 0.025);
    }
    north_line = "north of the disc, 1.0 m/s, +2h10 .. +3h20: " + std::to_string(q.size()) +
            " node-departures, (V - steering-law reference) / reference " + fmt("%+.2f %%", 100 * lowest) + " .. " +
            fmt("%+.2f %%\n", 100 * highest);
  }
  const double ref_s = seconds_since(t_ref);

  // Lower bound V >= (distance to the disc) / (r + max |v|) at every node and departure, with
  // max |v| over the water nodes of every layer (flow.nc holds currents at obstacle nodes too,
  // dry flats up to several m/s, which no vehicle meets).
  double vmax = 0;
  for (std::size_t p = 0; p < flow.u_mps.size(); ++p) {
    if (dry_at(p % n, flow.times[p / n])) continue;
    const double s = std::hypot(double(flow.u_mps[p]), double(flow.v_mps[p]));
    if (std::isfinite(s)) vmax = std::max(vmax, s);
  }
  std::string bounds;
  long violations_total = 0;
  for (const ValueFunction* V : {fast, slow}) {
    long violations = 0, checked = 0;
    double worst = 0;  // most negative (V - bound) / bound
    std::string where;
    for (std::size_t k = 0; k < V->departures.size(); ++k)
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) {
          const float v = V->at(k, i, j);
          if (!V->reachable(v)) continue;
          const double gap = std::max(target.distance_to_centre(g.x(i), g.y(j)) - target.radius_m, 0.0);
          const double bound = gap / (V->speed_mps + vmax);
          ++checked;
          if (v < bound * (1 - 1e-5) - 0.5) {
            ++violations;
            if ((v - bound) / bound < worst) {
              worst = (v - bound) / bound;
              where = "node (" + std::to_string(i) + ", " + std::to_string(j) + ") " + fmt("%.0f m", gap) +
                      " from the disc, departure +" + fmt("%.0f min", (V->departures[k] - window_start) / 60) + ": V " +
                      fmt("%.1f s", v) + " < " + fmt("%.1f s", bound);
            }
          }
        }
    bounds += "  r = " + fmt("%.1f", V->speed_mps) + ": " + std::to_string(violations) + " of " + std::to_string(checked) +
              " reachable node-departures below the bound" + (violations ? "; worst " + where : "") + "\n";
    violations_total += violations;
  }

  std::printf("\n== Sado: solver V vs reference (tests/test_value_reference_sado.cpp) ==\n"
              "%zu sample nodes, departures +0, +1h10, +2h10, +3h30, +6h, +9h from %s; flow %s clearance; max |v| %.2f m/s\n"
              "%s\n%slower bound (distance to disc) / (r + max|v|):\n%s"
              "chain %.1f s, reference %.1f s (%ld nodes settled; %d paths polished, by up to %.1f %%; %d of %d "
              "shorter with K = 8; %d shorter by the steering laws; %d of %d V called short searched at 12.5 m "
              "shorter), total %.1f s\n",
              samples.size(), format_iso8601(window_start).c_str(), flow.clearance_m.empty() ? "without" : "with", vmax,
              tables.c_str(), north_line.c_str(), bounds.c_str(), chain_s, ref_s, settled_total, polished, 100 * polish_most, finer_better,
              finer_tried, shot_better, finest_better, finest_tried,
              seconds_since(t_start));
  for (const auto& [name, count] : dropped) std::printf("%s: %d anchors without a wet node nearby\n", name.c_str(), count);
  std::fflush(stdout);
  WARN(total << " comparisons: " << fmt("%.1f %%", total ? 100.0 * within_total / total : 0.0)
             << " within -0.5 %..+1.0 %, " << beyond_total << " beyond +-2.5 %; " << violations_total
             << " lower-bound violations (tables on stdout, samples in " << (work / "reference_samples.csv").string() << ")");

  CHECK(samples.size() >= 30);
  CHECK(total >= 300);
  // The boundary-accuracy issue's share: 95 % within the band (440 of 456 on 2026-12-24, with the
  // finer grid next to the target; 435 on 2026-12-21; 439 on 2026-12-25 with the approaches
  // flown from 600 m). Its "none beyond +-2.5 %": met since the approaches reach 600 m (the worst
  // +2.35 %, (150, 31) at 1.0 m/s, +2h10; +2.67 % from 500 m, docs/solver.md).
  CHECK(within_total >= 0.95 * total);
  CHECK(beyond_total == 0);
  CHECK(violations_total == 0);

  // The paths V steers from every sample (planners/trajectory.hpp, with the final approach, as
  // derive flies the plans' paths), against V: the share within 1 % and the tails.
  Stats bounded;  // V against the best of the references and its own path
  int path_better = 0;
  const CurrentSampler current(flow);
  for (const ValueFunction* V : {fast, slow}) {
    const ValueSampler value(*V, &current);
    const TargetApproach approach(flow, target, V->speed_mps, nullptr, flown_approach_options(va.settings));
    TrajectoryOptions o;
    o.record_points = false;
    o.final_approach = &approach;
    // (path - V) / V of the path from (t0, x, y), +inf when it is lost; none when V says unreachable.
    // Returns the path's time when it arrives, else NaN.
    auto add_path = [&](std::vector<double>& to, UtcSeconds t0, double x, double y) {
      const Trajectory t = optimal_trajectory(value, current, target, t0, x, y, o);
      if (t.status == TrajectoryStatus::unreachable) return double(NAN);
      const bool reached = t.status == TrajectoryStatus::reached;
      to.push_back(reached ? (t.travel_time_s() - t.expected_time_s) / t.expected_time_s : INFINITY);
      return reached ? t.travel_time_s() : double(NAN);
    };
    // Sorted in place; the share within 1 %.
    auto share_within_1pc = [](std::vector<double>& rel) {
      std::sort(rel.begin(), rel.end());
      return double(std::count_if(rel.begin(), rel.end(), [](double e) { return std::fabs(e) <= 0.01; })) / rel.size();
    };
    std::vector<double> late;
    for (std::size_t m = 0; m < starts[V].size(); ++m) {
      const LeastTimeQuery& q = starts[V][m];
      const double flown = add_path(late, q.t0, q.x, q.y);
      // A path that arrives is a feasible path too, so an upper bound on the least time like the
      // references: the band again against the best of the three (below).
      const auto [v, r] = compared[V][m];
      if (!std::isfinite(flown) || !std::isfinite(r)) continue;
      const double best = std::min(r, flown);
      bounded.add({"", (v - best) / best, false, false});
      path_better += flown < (1 - 0.005) * r;
    }
    REQUIRE(late.size() >= 200);
    const double within = share_within_1pc(late);
    std::printf("r = %.1f m/s: paths steered from %zu samples: %.1f %% within 1 %% of V; 5th percentile %+.2f %%, "
                "95th %+.2f %%, worst %+.1f %%\n",
                V->speed_mps, late.size(), 100 * within, 100 * late[late.size() / 20],
                100 * late[late.size() * 19 / 20], 100 * late.back());
    INFO("speed " << V->speed_mps);
    // 98.7 % and 98.7 % on 2026-12-25 (fifth session) with value.nc's en-route layers 200 s apart
    // between the departures (core/departure_window.hpp): (104, 73) at 1.0 m/s, +0, waited at the
    // wrong end of a flooding bar, +3.9 % -> +0.26 %; the misses left are next to the disc.
    // 97.4 % and 98.7 % on 2026-12-25 (later) with the paths that still miss V polished
    // (planners/path_polish.hpp): at 1.0 m/s three of the six misses are paths quicker than V by
    // 1.4-1.8 %, next to the disc, where the polish found ways the references did not ((149, 32)
    // at +2h10: 1386 s, V 1408 s, the steering-law reference 1412 s); at 0.7 m/s 8 misses -> 3.
    // 97.8 % and 96.5 % on 2026-12-25, with look-aheads of 200 s and 800 s beside the 400 s one
    // where it misses (planners/lookahead_path.hpp); 96.9 % and 96.1 % on 2026-12-24, with the
    // finer grid next to the target (core/solver/target_refinement.hpp; the paths read value.nc's
    // 100 m nodes there, and did no better steered by the finer grid's own V: docs/solver.md);
    // 97.4 % and 93.4 % on 2026-12-22, with the final approach's handovers to later layers
    // (96.9 % and 90.4 % without the look-ahead path, 95.2 % and 89.9 % without either, planners/
    // lookahead_path.hpp); on 2026-12-21 (evening), the fallback step judging its heading four steps
    // ahead by a midpoint step (95 % and 89 %, the worst +8 % and +6 %, three steps straight
    // ahead; 91 % and 80 %, the worst +205 % and +110 %, one step ahead; 85 % and 68 %
    // before value.nc kept the en-route layers and shore points; docs/solver.md); the rest next
    // to the target. At 0.7 m/s 93 % until the solver timed its legs' clearance (docs/solver.md,
    // "Legs checked at the time the vehicle passes"): along the flooding flats V came down by
    // 1-4 %, to within 0.5 % of the reference refined to 14 m at four of six samples, and the
    // paths, crawling along the shore, did not follow; that gap is open (issue 10).
    CHECK(within >= 0.98);
    CHECK(late[late.size() / 20] >= -0.005);  // no path much quicker than its V
    CHECK(late.back() <= 0.15);               // none lost, none that waits for the next tide

    // And from everywhere: every fifth node that can arrive, at every sixth departure (the
    // samples above sit where paths are hardest: next to the disc, along banks and flats).
    std::vector<double> everywhere;
    for (std::size_t k = 0; k < V->departures.size(); k += 6)
      for (int j = 1; j < g.ny; j += 5)
        for (int i = 2; i < g.nx; i += 5)
          if (const float v = V->at(k, i, j); V->reachable(v) && v > 0)
            add_path(everywhere, V->departures[k], g.x(i), g.y(j));
    REQUIRE(everywhere.size() >= 2000);
    const double within_everywhere = share_within_1pc(everywhere);
    const auto late_everywhere = std::count_if(everywhere.begin(), everywhere.end(), [](double e) { return e > 0.01; });
    std::printf("r = %.1f m/s: paths steered from %zu nodes (every fifth, every sixth departure): %.2f %% within 1 %% "
                "of V, %ld more than 1 %% late; 95th percentile %+.2f %%\n",
                V->speed_mps, everywhere.size(), 100 * within_everywhere, static_cast<long>(late_everywhere),
                100 * everywhere[everywhere.size() * 19 / 20]);
    // 99.91 % and 99.83 % on 2026-12-25 (fifth session) with the en-route layers between the
    // departures and the approaches' wide search at every time next to the disc (99.78 % at 0.7 m/s
    // with the layers alone), 1 and 0 paths more than 1 % late (8 at 0.7 m/s before the layers,
    // along the flooding flats); the rest are paths quicker than V next to the disc and behind a
    // headland, where V is above the least time (docs/solver.md).
    // 99.91 % and 99.57 % on 2026-12-25 (later) with the polish (at 0.7 m/s 12 of the 20 misses
    // now paths quicker than V); 99.76 % and 98.97 % on 2026-12-25 with the three look-aheads; 99.70 % and 98.73 % on
    // 2026-12-24 with the finer grid next to the target; 99.25 % and
    // 98.4 % on 2026-12-22 with the handovers and the look-ahead path (99.0 % and
    // 97.6 % with the handovers alone); 99.0 % and 97.1 % on 2026-12-21 (evening; 98.95 % and
    // 96.15 % with the fallback step judged three steps straight ahead, 94.9 % and 87.3 % one step ahead).
    CHECK(within_everywhere >= (V->speed_mps > 0.9 ? 0.998 : 0.997));
    CHECK(late_everywhere <= static_cast<long>(everywhere.size() / 2000));
  }
  // The band against the best known upper bound: the better of the references and the path V
  // steers from the sample. Where the path beats the references it shows how long they are
  // (east of the target at 0.7 m/s, +0: reference 9401 s, path 9172 s, V 9164 s), and next to the
  // disc how long V is ((149, 32), 0.7 m/s, +1h10: V 1969 s, reference 1971 s, path 1928 s,
  // +2.1 %). The path is steered by V, so this is no independent check: a second view.
  // 2026-12-25 (fourth session): 443 of 456 in band (the references alone 439), none beyond 2.5 %,
  // the highest +2.35 % ((150, 31), 1.0 m/s, +2h10, as against the references), 12 paths more
  // than 0.5 % quicker than the references.
  std::printf("against the best of the references and V's own path: %zu of %zu within -0.5 %%..+1.0 %%, %d beyond "
              "+-2.5 %%, V at most %+.2f %% above it; %d paths more than 0.5 %% quicker than the references\n",
              std::size_t(bounded.in_band), bounded.n, bounded.beyond, 100 * bounded.max, path_better);
  CHECK(bounded.n >= 0.95 * total);
  CHECK(bounded.in_band >= 0.95 * bounded.n);
  CHECK(bounded.beyond == 0);
  std::fflush(stdout);

  // The plans' paths V steers, at both speeds (the free-time plan's slow vehicle included).
  const MapsArtefact maps = read_maps(work / "maps.nc");
  REQUIRE(maps.trajectories.size() >= 4);
  for (const NamedTrajectory& t : maps.trajectories) {
    INFO(t.name << " (" << t.speed_mps << " m/s): V " << t.path.expected_time_s << " s, path " << t.path.travel_time_s()
                << " s");
    REQUIRE(t.path.status == TrajectoryStatus::reached);
    CHECK(std::fabs(t.path.travel_time_s() - t.path.expected_time_s) <= 0.01 * t.path.expected_time_s);
  }
}
