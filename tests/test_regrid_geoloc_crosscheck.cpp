// An independent check of regrid: GDAL's geolocation-array warp (gdalwarp -geoloc) of the
// same forecast.nc onto the same Cartesian grid, rotated to the grid axes by the direction
// of true north found with a step north (tests/support/model_fixtures.hpp), not by the
// meridian convergence regrid uses. GDAL's warp never rotates vectors and is biased next to
// masks, so nodes near land are left out; everywhere else the two must agree.
#include <catch2/catch.hpp>

#include <gdal_priv.h>
#include <gdal_utils.h>

#include <cmath>
#include <memory>

#include "io/artefacts/forecast_artefact.hpp"
#include "io/stages/ingest_stage.hpp"
#include "io/stages/regrid_stage.hpp"
#include "io/scenario/scenario.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/gdal_datasets.hpp"
#include "tests/support/model_fixtures.hpp"
#include "tests/support/scenario_text.hpp"

using namespace tideplan;
using namespace tideplan::test;

namespace {

// A current that varies across the model (0.1 to 1.2 m/s) and in time. The model lies 180 km
// east of its UTM zone's central meridian, where true north is 1.3 degrees off grid north, so
// a rotation left out shows as 0.016 m/s and one applied the wrong way as twice that.
PlaneVector sloping_current(double t, double x, double y) {
  const double w = 2 * M_PI * t / 44712;
  return {0.3 + 2e-4 * (x - 680000) * std::cos(w), 0.4 - 1.5e-4 * (y - 4260000) + 0.2 * std::sin(w)};
}

bool island(int r, int c) { return r >= 14 && r < 19 && c >= 20 && c < 26; }

struct QuietGdal {
  QuietGdal() { CPLPushErrorHandler(CPLQuietErrorHandler); }
  ~QuietGdal() { CPLPopErrorHandler(); }
};

// gdalwarp -geoloc of one forecast.nc variable onto the flow grid, one band per time.
Dataset geoloc_warp(const std::filesystem::path& forecast_nc, const std::string& variable, const FlowField& flow) {
  const std::string source = "NETCDF:\"" + forecast_nc.string() + "\":" + variable;
  // GDAL remarks, each time it opens the file, that row and col are not lon/lat dimensions:
  // they are not, by design (curvilinear coordinates).
  const QuietGdal quiet;
  const Dataset src = open_raster(source);
  const PlaneGrid& g = flow.grid;
  const std::string te[4] = {std::to_string(g.x(0) - g.dx_m / 2), std::to_string(g.y(0) - g.dx_m / 2),
                             std::to_string(g.x(g.nx - 1) + g.dx_m / 2), std::to_string(g.y(g.ny - 1) + g.dx_m / 2)};
  const std::string nx = std::to_string(g.nx), ny = std::to_string(g.ny);
  const char* args[] = {"-geoloc", "-t_srs", flow.crs_wkt.c_str(), "-te", te[0].c_str(), te[1].c_str(),
                        te[2].c_str(), te[3].c_str(), "-ts", nx.c_str(), ny.c_str(), "-r", "bilinear", "-et", "0",
                        "-dstnodata", "nan", "-ot", "Float32", "-of", "MEM", nullptr};
  GDALWarpAppOptions* options = GDALWarpAppOptionsNew(const_cast<char**>(args), nullptr);
  REQUIRE(options);
  GDALDatasetH in = GDALDataset::ToHandle(src.get());
  int usage_error = 0;
  Dataset out(GDALDataset::FromHandle(GDALWarp("", nullptr, 1, &in, options, &usage_error)));
  GDALWarpAppOptionsFree(options);
  REQUIRE(out);
  REQUIRE(usage_error == 0);
  REQUIRE(out->GetRasterCount() == static_cast<int>(flow.times.size()));
  return out;
}

// Band k + 1 of a warped dataset at node (i, j): GDAL's rows run north to south.
double warped(GDALDataset& d, std::size_t k, int i, int j, int ny) {
  float value = 0;
  REQUIRE(d.GetRasterBand(static_cast<int>(k) + 1)->RasterIO(GF_Read, i, ny - 1 - j, 1, 1, &value, 1, 1, GDT_Float32, 0,
                                                             0) == CE_None);
  return value;
}

}  // namespace

TEST_CASE("regrid agrees with GDAL's geolocation warp of forecast.nc away from land, after rotating GDAL's east/north") {
  GDALAllRegister();
  const auto dir = temp_dir("geoloc-crosscheck");
  ModelFixture f;
  f.grid.rows = 36, f.grid.cols = 48, f.grid.rotation_deg = 30;
  f.times_s = every_10min(3);
  f.grid.origin_x = 680000;
  f.current = sloping_current;
  f.land = island;
  write_cf((dir / "cf.nc").string(), f);

  const ScenarioText st = scenario_around_middle(f, (dir / "cf.nc").string(), "cf", (dir / "out").string(), 0.012, 0.01);
  write_text(dir / "s.yaml", st.yaml());
  const Scenario s = load_scenario(dir / "s.yaml");

  const ForecastArtefact a = ingest_forecast(s);
  const auto forecast_nc = dir / "forecast.nc";
  write_forecast(forecast_nc, a, {"test", "test", ""});
  const FlowField flow = regrid_forecast(s, read_forecast(forecast_nc).forecast);
  const Dataset east = geoloc_warp(forecast_nc, "eastward_velocity", flow);
  const Dataset north = geoloc_warp(forecast_nc, "northward_velocity", flow);

  const Projection plane(flow.crs_wkt);
  const PlaneGrid& g = flow.grid;
  double worst = 0, worst_exact = 0, unrotated = 0;
  std::size_t checked = 0, land_nodes = 0;
  for (std::size_t k = 0; k < flow.times.size(); ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        double r, c;
        model_coordinates(f.grid, g.x(i), g.y(j), r, c);
        if (r < 0 || c < 0 || r > f.grid.rows - 1 || c > f.grid.cols - 1) continue;  // outside the model
        const std::size_t p = flow.at(k, i, j);
        if (k == 0 && island(int(std::round(r)), int(std::round(c))) && r > 14.5 && r < 17.5 && c > 20.5 && c < 24.5)
          land_nodes += flow.obstacle[p];
        // Two model cells clear of the island: there GDAL's warp mixes in its nodata edge.
        if (r > 14 - 2 && r < 18 + 2 && c > 20 - 2 && c < 25 + 2) continue;
        REQUIRE_FALSE(flow.obstacle[p]);
        double lon, lat;
        plane.to_geo(g.x(i), g.y(j), lon, lat);
        const double e = warped(*east, k, i, j, g.ny), n = warped(*north, k, i, j, g.ny);
        const PlaneVector by_gdal = east_north_to_plane(plane, lon, lat, {e, n});
        REQUIRE(std::isfinite(by_gdal.x));
        worst = std::max({worst, std::fabs(flow.u_mps[p] - by_gdal.x), std::fabs(flow.v_mps[p] - by_gdal.y)});
        const PlaneVector exact = sloping_current(flow.times[k] - kFixtureEpoch, g.x(i), g.y(j));
        worst_exact = std::max({worst_exact, std::fabs(flow.u_mps[p] - exact.x), std::fabs(flow.v_mps[p] - exact.y)});
        // What a regrid that forgot the meridian convergence would be off by.
        unrotated = std::max({unrotated, std::fabs(flow.u_mps[p] - e), std::fabs(flow.v_mps[p] - n)});
        ++checked;
      }
  INFO("nodes compared " << checked << ", largest difference from GDAL " << worst << " m/s (without rotating GDAL's "
                         << unrotated << " m/s), from the exact current " << worst_exact << " m/s");
  REQUIRE(checked > 5000);
  REQUIRE(land_nodes > 10);      // the island is there, and regrid closes it
  REQUIRE(unrotated > 0.01);     // the check can see a rotation error...
  REQUIRE(worst < 3e-3);         // ...and finds none (GDAL's inverse geolocation is good to ~1e-3 here)
  REQUIRE(worst_exact < 1e-4);   // bilinear weights reproduce a linear current
}
