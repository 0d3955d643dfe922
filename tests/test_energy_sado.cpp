// scenarios/sado-energy.yaml end to end as an operator runs it (scripts/run-scenario: the
// synthetic forecast, every stage, QGIS's checks and the report), then the least energy E on
// the real job: between the bounds physics sets from the minimum-time V at every node and
// departure, the paths it steers from sampled cells against what it predicts, and the products
// read back as a GIS analyst would (GDAL) against maps.nc.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include "io/artefacts/flow_artefact.hpp"
#include "io/artefacts/maps_artefact.hpp"
#include "io/artefacts/value_artefact.hpp"
#include "planners/energy_trajectory.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/gdal_datasets.hpp"
#include "tests/support/published_scenario.hpp"

namespace fs = std::filesystem;
using namespace tideplan;
using namespace tideplan::test;

namespace {

const fs::path& published() {
  static const fs::path out = publish_shipped_scenario("sado-energy");
  return out;
}

}  // namespace

// One test case, its parts sections: the scenario runs once (a minute) for all of them.
TEST_CASE("sado-energy: E against the bounds V sets, the paths it steers, the products read back", "[energy][sado]") {
  SECTION("E between the bounds the minimum-time V sets, at every node and departure") {
    const ValueArtefact va = read_values(published() / "value.nc");
    REQUIRE(va.energy);
    const ValueFunction& E = *va.energy;
    const ValueFunction* T = va.for_speed(E.cost.top_speed());
    REQUIRE(T != nullptr);
    REQUIRE(E.departures == T->departures);
    // Every path takes at least V (the least time at full speed), at no less than the slowest
    // speed's rate; the full-speed minimum-time path is one of the paths E chooses from.
    const double c_min = E.cost.rates.front(), c_top = E.cost.top_rate();
    long both = 0, below = 0, above = 0, only_one = 0, nonzero_in_disc = 0;
    double low = 1e9, high = -1e9;
    for (std::size_t k = 0; k < E.departures.size(); ++k)
      for (int j = 0; j < E.grid.ny; ++j)
        for (int i = 0; i < E.grid.nx; ++i) {
          const float e = E.at(k, i, j), t = T->at(k, i, j);
          if (va.target.contains(E.grid.x(i), E.grid.y(j))) {
            nonzero_in_disc += e != 0;
            continue;
          }
          const bool re = E.reachable(e), rt = T->reachable(t);
          if (re != rt) {
            ++only_one;
            continue;
          }
          if (!re || t <= 0) continue;
          ++both;
          low = std::min(low, e / (c_min * t));
          high = std::max(high, e / (c_top * t));
          below += e < 0.995 * c_min * t;
          above += e > 1.005 * c_top * t;
        }
    std::printf("sado-energy: %ld node-departures; E / (c_min V) >= %.4f, E / (c_top V) <= %.4f; %ld reachable in only "
                "one of E and V\n", both, low, high, only_one);
    CHECK(both > 100000);
    CHECK(nonzero_in_disc == 0);
    CHECK(below == 0);
    CHECK(above <= both / 1000);
    CHECK(only_one <= both / 200);  // the front where the horizon cuts reachability off, within a cell
  }

  SECTION("the paths E steers use the energy it predicts; the plan and its trade-off") {
    const fs::path& out = published();
    const ValueArtefact va = read_values(out / "value.nc");
    const FlowField flow = read_flow(out / "flow.nc");
    REQUIRE(va.energy);
    const ValueFunction& E = *va.energy;
    const CurrentSampler current(flow);
    const ValueSampler sampler(E, &current);
    const TargetApproach approach = energy_final_approach(flow, va.target, E.cost, va.settings);  // as derive flies them
    const ValueFunction* T = va.for_speed(E.cost.top_speed());
    REQUIRE(T != nullptr);
    const ValueSampler least_time(*T, &current);
    const TargetApproach time_approach(flow, va.target, T->speed_mps, nullptr, flown_approach_options(va.settings));
    const FullSpeedPlan full_speed{least_time, &time_approach};
    std::vector<double> off;  // (used - E) / E
    for (std::size_t k : {std::size_t(0), E.departures.size() / 3, 2 * E.departures.size() / 3})
      for (int j = 3; j < E.grid.ny; j += 9)
        for (int i = 3; i < E.grid.nx; i += 9) {
          const float e = E.at(k, i, j);
          if (!E.reachable(e) || e <= 0) continue;
          const EnergyPath p =
              least_energy_path(sampler, current, va.target, E.departures[k], E.grid.x(i), E.grid.y(j), &approach,
                                &full_speed);
          off.push_back(p.path.status == TrajectoryStatus::reached ? (p.energy_used_j - p.expected_energy_j) / p.expected_energy_j
                                                                  : INFINITY);
        }
    std::sort(off.begin(), off.end());
    REQUIRE(off.size() >= 100);
    const double within = double(std::count_if(off.begin(), off.end(), [](double d) { return std::fabs(d) <= 0.01; })) / off.size();
    std::printf("sado-energy: %zu energy paths (E's, the full-speed plan V steers or the look-ahead on E, the cheapest, polished where it misses E): %.1f %% within 1 %% of E; 5th percentile %+.2f %%, 95th %+.2f %%, "
                "worst %+.1f %%\n", off.size(), 100 * within, 100 * off[off.size() / 20], 100 * off[off.size() * 19 / 20],
                100 * off.back());
    // 99.1 % (331 of 334), +0.65 % and +1.1 % on 2026-12-25 (later still) with the paths that still miss E polished
    // (planners/path_polish.hpp): (102, 75) at +0h +1.63 -> +0.66 %; the two 4.5 h paths from 11 km
    // out it could not better, turning their headings or (tried) their speeds.
    // 98.8 % (330 of 334), +0.68 % and +1.6 % on 2026-12-25 (later), with the approaches flown
    // from 600 m instead of 500 m: of the paths of 4.5 h leaving at +8h 11 km out, (39, 66) came
    // from under +0.7 % to +1.04 % and (39, 57) from +1.02 % to +1.14 % (their final approach flown
    // from further out), the price of V's accuracy next to the disc (docs/solver.md, "A finer grid
    // next to the target"); 99.1 % with the monotone cubic and 500 m;
    // 99.4 % (332 of 334), +0.66 % and +1.6 % on 2026-12-25, with look-aheads of 200 s and 800 s
    // beside the 400 s one where it misses; 98.5 % on 2026-12-24 with the solver's finer grid next
    // to the target; 98.2 % (328 of 334) within 1 %, 95th percentile +0.70 %, worst +2.0 % on 2026-12-22, with the
    // look-ahead path on E where both below miss E by over 0.5 % (planners/lookahead_path.hpp);
    // 97.3 % (325 of 334), +0.83 % and +2.3 % on 2026-12-21 (late night), with the full-speed plan V steers flown beside E's and the cheaper kept (docs/energy.md); 95.5 %,
    // +0.98 % and +2.7 % in the evening, each five-minute piece checked against E (flown at every
    // speed where it comes out over E) and the feedback law's fallback judged four steps ahead
    // (docs/planners.md); 92 %, +1.4 % and +4.9 % before; 84 %, +2.3 % and +16 % with the DP step's
    // speed and no approach, 73 % and +2.6 % before the feedback law flew between speed choices.
    // The rest: paths of hours along banks where E is below full speed's cost, and next to the
    // disc where E is above the flown approach. Not yet the 1 % of issue 18; guarded here.
    CHECK(within >= 0.99);
    CHECK(off[off.size() * 19 / 20] <= 0.02);
    CHECK(off.back() <= 0.05);
    CHECK(off[off.size() / 20] >= -0.01);  // no path much cheaper than E: E is no underestimate

    const MapsArtefact maps = read_maps(out / "maps.nc");
    REQUIRE(maps.energy);
    const EnergyPlan& plan = *maps.energy;
    INFO("plan: predicted " << plan.predicted_j << " J, flown " << plan.used_j << " J");
    CHECK(std::fabs(plan.used_j - plan.predicted_j) <= 0.01 * plan.predicted_j);
    CHECK(plan.saving() > 0.05);                     // slowing down in the tide pays
    CHECK(plan.travel_s > plan.time_plan_s);         // ... and costs time
    CHECK(plan.predicted_j <= plan.time_plan_j);     // never more than full speed

    // The trade-off (vehicle.cost.pareto_time_weights): a second under way worth more, the plan
    // is quicker and dearer, never beyond the minimum-time plan's time and energy.
    REQUIRE(plan.pareto.size() == 4);
    CHECK(plan.pareto.front().time_weight_j_per_s == 0);
    for (std::size_t k = 1; k < plan.pareto.size(); ++k) {
      const ParetoPoint &a = plan.pareto[k - 1], &b = plan.pareto[k];
      INFO("weights " << a.time_weight_j_per_s << " and " << b.time_weight_j_per_s << ": " << a.travel_s << " s, "
                      << a.energy_j << " J and " << b.travel_s << " s, " << b.energy_j << " J");
      CHECK(b.time_weight_j_per_s > a.time_weight_j_per_s);
      CHECK(b.travel_s <= a.travel_s * 1.005);
      CHECK(b.energy_j >= a.energy_j * 0.995);
      CHECK(b.travel_s >= plan.time_plan_s * 0.99);
      CHECK(b.energy_j <= plan.time_plan_j * 1.01);
  }
  }

  SECTION("the energy maps, rasters and waypoints as a GIS analyst reads them") {
    const fs::path& out = published();
    const MapsArtefact maps = read_maps(out / "maps.nc");
    REQUIRE(maps.energy);
    const MapLayer* e = maps.layer("energy_to_target");
    const MapLayer* margin = maps.layer("energy_budget_margin");
    const MapLayer* saving = maps.layer("energy_saving");
    REQUIRE(e);
    REQUIRE(margin);
    REQUIRE(saving);
    REQUIRE(maps.layer("energy_deploy_time"));
    // The GeoTIFF holds the layer (rows north first).
    const Dataset tif = open_raster(out / "energy_to_target.tif");
    GDALRasterBand* band = tif->GetRasterBand(1);
    const int nx = maps.grid.nx, ny = maps.grid.ny;
    REQUIRE(tif->GetRasterXSize() == nx);
    REQUIRE(tif->GetRasterYSize() == ny);
    std::vector<float> data(std::size_t(nx) * ny);
    REQUIRE(band->RasterIO(GF_Read, 0, 0, nx, ny, data.data(), nx, ny, GDT_Float32, 0, 0) == CE_None);
    int has_nodata = 0;
    const double nodata = band->GetNoDataValue(&has_nodata);
    long compared = 0, differ = 0, in_budget = 0, margins = 0;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const double v = e->values[maps.grid.index(i, j)];
        const float r = data[std::size_t(ny - 1 - j) * nx + i];
        const bool missing = std::isnan(r) || (has_nodata && r == nodata);
        if (std::isnan(v) != missing) ++differ;
        else if (!std::isnan(v)) ++compared, differ += std::fabs(r - v) > 1e-3 * std::max(1.0, v);
        in_budget += !std::isnan(v) && v <= *maps.energy->battery_wh;
        margins += !std::isnan(margin->values[maps.grid.index(i, j)]);
        const double s = saving->values[maps.grid.index(i, j)];
        if (!std::isnan(s)) CHECK(s < 1);
      }
    CHECK(compared > 1000);
    CHECK(differ == 0);
    CHECK(margins == in_budget);
    CHECK(in_budget > 0);
    CHECK(in_budget < compared);  // the budget leaves some of the water out of reach

    // The waypoints of the energy plan carry its speed schedule: candidate speeds, not all one.
    std::ifstream csv(out / "waypoints" / "energy_lauv-1.csv");
    REQUIRE(csv);
    std::string line;
    std::getline(csv, line);
    CHECK(line == "lat,lon,time,speed,heading_deg,speed_over_ground_mps");
    std::set<std::string> speeds;
    while (std::getline(csv, line)) {
      std::stringstream ss(line);
      std::string f[4];
      for (auto& c : f) std::getline(ss, c, ',');
      speeds.insert(f[3]);
  }
  CHECK(speeds.size() >= 2);
  for (const std::string& s : speeds) CHECK(std::stod(s) >= 0.3 - 1e-9);
  }
}
