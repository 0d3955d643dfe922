// scenarios/sado-depth.yaml end to end as an operator runs it (scripts/run-scenario: the layered
// synthetic forecast, every stage, QGIS's checks and the report), then the travel-depth value
// functions on the real job: never slower than holding a depth, never faster than physics
// allows, paths steered by them that arrive when they predict and change depth where it pays,
// and the products read back as a GIS analyst would (GDAL, the waypoint files). The layered
// forecast itself against the vertical structure it is written with.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

#include "io/artefacts/flow_artefact.hpp"
#include "io/artefacts/maps_artefact.hpp"
#include "io/artefacts/value_artefact.hpp"
#include "planners/depth_products.hpp"
#include "planners/depth_trajectory.hpp"
#include "synthetic/vertical_structure.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/gdal_datasets.hpp"
#include "tests/support/published_scenario.hpp"
#include "tests/support/reference_depth_time.hpp"

namespace fs = std::filesystem;
using namespace tideplan;
using namespace tideplan::test;

namespace {

const fs::path& published() {
  static const fs::path out = publish_shipped_scenario("sado-depth");
  return out;
}

const std::vector<double> kDepths{2, 6, 12};
constexpr double kVerticalSpeed = 0.3;

ValueFunction depth_value(const fs::path& out, double depth, const char* file) {
  char folder[32];
  std::snprintf(folder, sizeof folder, "depth-%gm", depth);
  ValueArtefact a = read_values(out / folder / file);
  REQUIRE(a.by_speed.size() == 1);
  return std::move(a.by_speed.front());
}

FlowField depth_flow(const fs::path& out, double depth) {
  char folder[32];
  std::snprintf(folder, sizeof folder, "depth-%gm", depth);
  return read_flow(out / folder / "flow.nc");
}

}  // namespace

TEST_CASE("layered synthetic forecast: the layers average to the depth-averaged current, the exchange to nothing",
          "[depth]") {
  VerticalStructure v;
  v.layers = 10;
  const std::vector<double> f = v.thickness(), P = v.profile(), X = v.exchange();
  double fP = 0, fX = 0;
  for (int k = 0; k < v.layers; ++k) fP += f[k] * P[k], fX += f[k] * X[k];
  CHECK(fP == Approx(1).epsilon(1e-12));
  CHECK(fX == Approx(0).margin(1e-12));
  // Faster at the surface than at the bed, the exchange out at the surface and in at the bed.
  CHECK(P.front() > 1.05);
  CHECK(P.back() < 0.8);
  CHECK(X.front() > 0.8);
  CHECK(X.back() < -0.8);
  StaggeredFlow flow;
  flow.u_mps = {0.6f, -0.4f, 0.05f};
  flow.v_mps = {0.0f, 0.2f, -0.1f};
  flow.u_seaward = {1.0f, -1.0f, 0.5f};
  flow.v_seaward = {0.0f, 0.0f, 0.0f};
  flow.u_depth_m = flow.v_depth_m = {20.0f, 8.0f, 0.5f};
  std::vector<double> mean_u(3, 0.0), mean_v(3, 0.0);
  std::vector<float> u, w;
  for (int k = 0; k < v.layers; ++k) {
    v.layer_currents(flow, k, u, w);
    for (int p = 0; p < 3; ++p) mean_u[p] += f[k] * u[p], mean_v[p] += f[k] * w[p];
    if (k == v.layers - 1) {
      // 20 m of water: the ebb of 0.6 m/s at the bed is 0.6 P - 0.15 (20 / 25) |X| seaward.
      CHECK(u[0] == Approx(0.6 * P.back() + 0.15 * 0.8 * X.back()).epsilon(1e-6));
    }
  }
  for (int p = 0; p < 3; ++p) {
    CHECK(mean_u[p] == Approx(flow.u_mps[p]).margin(1e-6));
    CHECK(mean_v[p] == Approx(flow.v_mps[p]).margin(1e-6));
  }
}

// One test case, its parts sections: the scenario runs once (a minute) for all of them.
TEST_CASE("sado-depth: V with the choice of depth against holding one and physics, the paths, the products",
          "[depth][sado]") {
  const fs::path& out = published();
  std::vector<ValueFunction> chosen, held;
  std::vector<FlowField> flows;
  for (double z : kDepths) {
    chosen.push_back(depth_value(out, z, "value.nc"));
    held.push_back(depth_value(out, z, "fixed_value.nc"));
    flows.push_back(depth_flow(out, z));
  }
  TravelDepths depths;
  depths.depths_m = kDepths;
  depths.vertical_speed_mps = kVerticalSpeed;
  const ValueArtefact central = read_values(out / "value.nc");
  const TargetDisc target = central.target;

  SECTION("choosing the depth is never slower than holding it, nor faster than physics allows") {
    double vmax = 0;
    for (const FlowField& f : flows) vmax = std::max(vmax, f.max_speed_mps());
    const double r = chosen[0].speed_mps;
    long both = 0, slower = 0, lost = 0, faster_than_physics = 0, lower = 0;
    double worst_slower = 0;
    for (std::size_t k = 0; k < kDepths.size(); ++k) {
      const ValueFunction& C = chosen[k];
      const ValueFunction& H = held[k];
      REQUIRE(C.departures == H.departures);
      for (std::size_t d = 0; d < C.departures.size(); ++d)
        for (int j = 0; j < C.grid.ny; ++j)
          for (int i = 0; i < C.grid.nx; ++i) {
            const float c = C.at(d, i, j), h = H.at(d, i, j);
            const bool cr = C.reachable(c), hr = H.reachable(h);
            if (hr && !cr) ++lost;
            if (cr) {
              const double bound = std::max(0.0, target.distance_to_centre(C.grid.x(i), C.grid.y(j)) - target.radius_m) /
                                   (r + vmax);
              faster_than_physics += c < bound * (1 - 2e-4);
            }
            if (!(cr && hr)) continue;
            ++both;
            // The march's own round-off and heading search: a second, or 1e-4 of V.
            if (c > h + std::max(1.0, 1e-4 * h)) ++slower, worst_slower = std::max(worst_slower, double(c - h));
            lower += c < h - 1;
          }
    }
    std::printf("sado-depth: %ld node-departures reachable both ways; choosing slower at %ld (worst %.1f s), lower "
                "at %ld; %ld reachable only holding; %ld below the physical bound\n",
                both, slower, worst_slower, lower, lost, faster_than_physics);
    CHECK(both > 100000);
    CHECK(slower <= both / 1000);
    CHECK(worst_slower < 30);
    CHECK(lost == 0);
    CHECK(faster_than_physics == 0);
    CHECK(lower > both / 10);  // the choice matters somewhere: the deeper depths especially
  }

  SECTION("V and what the choice saves against an independent search over depths and nodes") {
    // tests/support/reference_depth_time.hpp: a label-setting search over (depth, node), its own
    // interpolation, changes of depth in place. From a lattice of cells at 2 and 6 m, leaving 1 h
    // and 2 h into the window (the flood; later departures crawl against the ebb, where the
    // search's 32 headings through nodes come out 5-7 % long, with or without the choice).
    std::vector<const FlowField*> fp;
    for (const FlowField& f : flows) fp.push_back(&f);
    DepthReferenceOptions o;
    const ReferenceDepthTime ref(fp, depths, target, chosen[0].speed_mps, o);
    o.change_depth = false;
    const ReferenceDepthTime ref_held(fp, depths, target, chosen[0].speed_mps, o);
    const ValueFunction& V0 = chosen[0];
    struct Sample {
      std::size_t d, k;
      int i, j;
    };
    std::vector<Sample> samples;
    for (std::size_t d : {6, 12})
      for (std::size_t k : {0, 1})
        for (int j = 8; j < V0.grid.ny; j += 14)
          for (int i = 8; i < V0.grid.nx; i += 18)
            if (chosen[k].reachable(chosen[k].at(d, i, j)) && chosen[k].reachable(held[k].at(d, i, j)) &&
                target.distance_to_centre(V0.grid.x(i), V0.grid.y(j)) > 1000)
              samples.push_back({d, k, i, j});
    std::vector<double> rc(samples.size()), rh(samples.size());
#pragma omp parallel for schedule(dynamic, 1)
    for (std::size_t m = 0; m < samples.size(); ++m) {
      const Sample& q = samples[m];
      rc[m] = ref.least_time(V0.departures[q.d], q.i, q.j, q.k, V0.horizon_end);
      rh[m] = ref_held.least_time(V0.departures[q.d], q.i, q.j, q.k, V0.horizon_end);
    }
    int in_band = 0, savings = 0, savings_agree = 0;
    double worst_above = -1;
    for (std::size_t m = 0; m < samples.size(); ++m) {
      const Sample& q = samples[m];
      const double vc = chosen[q.k].at(q.d, q.i, q.j), vh = held[q.k].at(q.d, q.i, q.j);
      REQUIRE(std::isfinite(rc[m]));
      const double e = vc / rc[m] - 1;
      in_band += e >= -0.02 && e <= 0.01;
      worst_above = std::max(worst_above, e);
      const double s_solver = vh - vc, s_ref = rh[m] - rc[m];
      if (std::max(s_solver, s_ref) > 60) {
        ++savings;
        savings_agree += std::fabs(s_solver - s_ref) <= std::max(60.0, 0.25 * s_ref);
      }
    }
    std::printf("sado-depth against the search over depths: %zu samples, %d with V within -2 .. +1 %% of it (worst "
                "%+.2f %% above); choosing saves more than a minute at %d, the two savings agreeing (60 s or 25 %%) at %d\n",
                samples.size(), in_band, 100 * worst_above, savings, savings_agree);
    CHECK(samples.size() > 60);
    CHECK(in_band >= 0.9 * samples.size());
    CHECK(worst_above < 0.02);
    CHECK(savings > 10);
    CHECK(savings_agree >= 0.85 * savings);
  }

  SECTION("paths steered by the depth value functions arrive when they predict, and change depth where it pays") {
    std::vector<CurrentSampler> currents;
    std::vector<ValueSampler> values;
    currents.reserve(flows.size());
    values.reserve(flows.size());
    for (const FlowField& f : flows) currents.emplace_back(f);
    for (std::size_t k = 0; k < flows.size(); ++k) values.emplace_back(chosen[k], &currents[k]);
    std::vector<const CurrentSampler*> cp;
    std::vector<const ValueSampler*> vp;
    for (std::size_t k = 0; k < flows.size(); ++k) cp.push_back(&currents[k]), vp.push_back(&values[k]);
    std::vector<float> L;
    std::vector<int> start;
    launch_value(depths, chosen, L, start);
    const ValueFunction& V0 = chosen.front();
    const std::size_t n = V0.layer_size();
    const std::vector<MapLayer>& layers = read_maps(out / "maps.nc").layers;
    const MapLayer* saving = find_layer(layers, "depth_saving");
    REQUIRE(saving);
    // Cells every 7th row and column, at the window's departures every 2 h, and the 20 cells
    // where the choice saves most (at their best departure).
    struct Start {
      std::size_t layer, p;
    };
    std::vector<Start> starts;
    for (std::size_t d = 0; d < V0.departures.size(); d += 12)
      for (int j = 3; j < V0.grid.ny; j += 7)
        for (int i = 3; i < V0.grid.nx; i += 7) {
          const std::size_t p = V0.grid.index(i, j);
          if (start[d * n + p] >= 0 && L[d * n + p] > 600 && L[d * n + p] < 0.5 * V0.unreachable_s)
            starts.push_back({d, p});
        }
    std::vector<std::size_t> by_saving;
    for (std::size_t p = 0; p < n; ++p)
      if (std::isfinite(saving->values[p]) && saving->values[p] > 120) by_saving.push_back(p);
    std::sort(by_saving.begin(), by_saving.end(), [&](std::size_t a, std::size_t b) {
      return saving->values[a] > saving->values[b];
    });
    std::size_t gainers = std::min<std::size_t>(20, by_saving.size());
    for (std::size_t m = 0; m < gainers; ++m) {
      const std::size_t p = by_saving[m];
      std::size_t best = 0;
      for (std::size_t d = 1; d < V0.departures.size(); ++d)
        if (L[d * n + p] < L[best * n + p]) best = d;
      starts.push_back({best, p});
    }
    int within = 0, arrived = 0, changed = 0;
    std::vector<double> excess;
    for (std::size_t s = 0; s < starts.size(); ++s) {
      const auto [d, p] = starts[s];
      const double x = V0.grid.x(static_cast<int>(p % V0.grid.nx)), y = V0.grid.y(static_cast<int>(p / V0.grid.nx));
      const DepthPath path = launched_depth_path(vp, cp, depths, target, V0.departures[d], x, y,
                                                 static_cast<std::size_t>(start[d * n + p]));
      if (path.path.status != TrajectoryStatus::reached) continue;
      ++arrived;
      const double e = path.path.travel_time_s() / L[d * n + p] - 1;
      excess.push_back(e);
      within += std::fabs(e) <= 0.01;
      if (s + gainers >= starts.size()) changed += path.depth_changes > 0;
    }
    std::sort(excess.begin(), excess.end());
    const double p95 = excess.empty() ? 1 : excess[std::size_t(0.95 * (excess.size() - 1))];
    std::printf("sado-depth paths: %zu starts (%zu where the choice saves most), %d arrive, %d within 1 %% of L "
                "(95th percentile %+.2f %%, worst %+.2f %%); %d of the %zu change depth\n",
                starts.size(), gainers, arrived, within, 100 * p95, 100 * (excess.empty() ? 0 : excess.back()), changed,
                gainers);
    CHECK(starts.size() > 150);
    CHECK(arrived >= 0.97 * starts.size());
    // 92.7 % (1002 of 1081) and +1.24 % on the evening of 2026-12-21, the paths' fallback step
    // judging its heading four steps ahead by a midpoint step (93.2 % and +1.13 % three steps
    // straight ahead, 90.9 % six, 87.7 % eight; 90 % and +1.6 % one step ahead;
    // planners/trajectory.cpp, docs/planners.md).
    CHECK(within >= 0.90 * arrived);
    CHECK(p95 < 0.02);
    CHECK(changed >= 0.75 * gainers);
  }

  SECTION("the products as a GIS analyst reads them: GeoTIFFs, the depth plan's waypoints, the report") {
    const MapsArtefact maps = read_maps(out / "maps.nc");
    REQUIRE(maps.depth);
    REQUIRE(maps.depth->planned);
    for (const char* name : {"depth_saving", "depth_at_departure", "depth_time_to_target", "depth_vs_depth_average"}) {
      const MapLayer* l = maps.layer(name);
      REQUIRE(l);
      const Dataset tif = open_raster(out / (std::string(name) + ".tif"));
      const int nx = maps.grid.nx, ny = maps.grid.ny;
      REQUIRE(tif->GetRasterXSize() == nx);
      std::vector<float> data(std::size_t(nx) * ny);
      REQUIRE(tif->GetRasterBand(1)->RasterIO(GF_Read, 0, 0, nx, ny, data.data(), nx, ny, GDT_Float32, 0, 0) == CE_None);
      int has_nodata = 0;
      const double nodata = tif->GetRasterBand(1)->GetNoDataValue(&has_nodata);
      long compared = 0, differ = 0;
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          const double v = l->values[maps.grid.index(i, j)];
          const float r = data[std::size_t(ny - 1 - j) * nx + i];
          const bool missing = std::isnan(r) || (has_nodata && r == nodata);
          if (std::isnan(v) != missing) ++differ;
          else if (!std::isnan(v)) ++compared, differ += std::fabs(r - v) > 1e-3 * std::max(1.0, std::fabs(v));
        }
      INFO(name);
      CHECK(compared > 1000);
      CHECK(differ == 0);
    }
    // The depth to dive to at each departure: a band per departure, its time the description,
    // the depths the vehicle has, and at t*_D's departure the depth_at_departure map.
    {
      REQUIRE(maps.depth_by_departure);
      const Dataset tif = open_raster(out / "depth_by_departure.tif");
      const ValueFunction& V0 = chosen.front();
      REQUIRE(tif->GetRasterCount() == static_cast<int>(V0.departures.size()));
      const int nx = maps.grid.nx, ny = maps.grid.ny;
      std::vector<float> band(std::size_t(nx) * ny);
      long mapped = 0, foreign = 0, agree = 0, compared = 0;
      for (int b = 0; b < tif->GetRasterCount(); b += 12) {
        GDALRasterBand* rb = tif->GetRasterBand(b + 1);
        CHECK(std::string(rb->GetDescription()) == format_iso8601(V0.departures[b]));
        REQUIRE(rb->RasterIO(GF_Read, 0, 0, nx, ny, band.data(), nx, ny, GDT_Float32, 0, 0) == CE_None);
        for (float z : band) {
          if (std::isnan(z)) continue;
          ++mapped;
          foreign += std::find(kDepths.begin(), kDepths.end(), z) == kDepths.end();
        }
      }
      const MapLayer* t_d = maps.layer("depth_deploy_time");
      const MapLayer* z_d = maps.layer("depth_at_departure");
      const std::size_t n = maps.grid.size();
      for (std::size_t p = 0; p < n; ++p) {
        if (std::isnan(z_d->values[p])) continue;
        std::size_t layer = 0;
        for (std::size_t d = 1; d < V0.departures.size(); ++d)
          if (std::fabs(V0.departures[d] - t_d->values[p]) < std::fabs(V0.departures[layer] - t_d->values[p])) layer = d;
        ++compared;
        agree += maps.depth_by_departure->depth_m[layer * n + p] == z_d->values[p];
      }
      CHECK(mapped > 10000);
      CHECK(foreign == 0);
      CHECK(compared > 1000);
      CHECK(agree == compared);
    }
    // The travel depths are depths the vehicle has; the depth plan's path flies as predicted.
    const MapLayer* start = maps.layer("depth_at_departure");
    for (double z : start->values)
      if (!std::isnan(z)) CHECK(std::find(kDepths.begin(), kDepths.end(), z) != kDepths.end());
    CHECK(maps.depth->flown_s == Approx(maps.depth->predicted_s).epsilon(0.01));
    CHECK(maps.depth->predicted_s <= maps.depth->fixed_s + 1);
    // The waypoints carry the depth to hold from each point: a launch at the surface, then travel depths.
    std::ifstream csv(out / "waypoints" / "depth_lauv-1.csv");
    REQUIRE(csv);
    std::string header, line;
    std::getline(csv, header);
    CHECK(header == "lat,lon,time,speed,heading_deg,speed_over_ground_mps,depth_m");
    int rows = 0;
    while (std::getline(csv, line)) {
      const double z = std::stod(line.substr(line.rfind(',') + 1));
      CHECK((rows == 0 ? z == 0 : std::find(kDepths.begin(), kDepths.end(), z) != kDepths.end()));
      ++rows;
    }
    CHECK(rows > 10);
    // The report says where and by how much choosing the depth beats the best single depth.
    std::stringstream report;
    report << std::ifstream(out / "report.html").rdbuf();
    CHECK(report.str().find("Travel depth: the vehicle choosing its depth") != std::string::npos);
    CHECK(report.str().find("against the best single depth held throughout") != std::string::npos);
  }
}
