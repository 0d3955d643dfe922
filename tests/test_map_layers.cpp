// A map product is a described layer (core/products/map_layer.hpp): maps.nc stores any layer
// with its description and reads it back, and the export makes its GeoTIFF, with no edit to
// either writer. The product here is made up for the test, as a new planner's would be.
#include <catch2/catch.hpp>

#include <ogr_spatialref.h>

#include <cmath>

#include "io/artefacts/maps_artefact.hpp"
#include "io/exports/product_rasters.hpp"
#include "tests/support/fixtures.hpp"

using namespace tideplan;
namespace fs = std::filesystem;

namespace {

std::string utm29n() {
  OGRSpatialReference srs;
  srs.importFromEPSG(32629);
  char* wkt = nullptr;
  srs.exportToWkt(&wkt);
  std::string out(wkt);
  CPLFree(wkt);
  return out;
}

MapLayer field(const PlaneGrid& g, std::string name, LayerValues kind, std::string title, double (*f)(double, double)) {
  MapLayer l;
  l.name = std::move(name);
  l.long_name = "a test field of " + l.name;
  const std::string joules("J");  // (assigning a literal trips a GCC 12 -Wrestrict false positive)
  if (kind == LayerValues::quantity) l.units = joules;
  l.kind = kind;
  l.raster_title = std::move(title);
  l.values.resize(g.size());
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) l.values[g.index(i, j)] = f(g.x(i), g.y(j));
  return l;
}

}  // namespace

TEST_CASE("a new map layer goes through maps.nc and out as its own GeoTIFF without a writer knowing it") {
  const fs::path work = test::temp_dir("map-layers");
  MapsArtefact a;
  a.grid = {7, 5, 500000.0, 4250000.0, 100.0, 100.0};
  a.crs_wkt = utm29n();
  a.target = {500300, 4250200, 50};
  a.vehicle_name = "auv";
  const UtcSeconds origin = 1.5e9;
  a.layers.push_back(field(a.grid, "deploy_time", LayerValues::utc_time, "t*", [](double x, double) {
    return 1.5e9 + (x - 500000.0) * 3.0;
  }));
  a.layers.push_back(field(a.grid, "energy_to_target", LayerValues::quantity, "energy to target", [](double x, double y) {
    return x - 500000.0 > 400 ? NAN : 1000.0 + (x - 500000.0) + 0.5 * (y - 4250000.0);
  }));
  a.layers.back().ramp = LayerRamp::diverging;
  a.layers.push_back(field(a.grid, "hidden_helper", LayerValues::quantity, "", [](double, double) { return 2.0; }));
  write_maps(work / "maps.nc", a, {"test", "map-layers", ""});

  const MapsArtefact b = read_maps(work / "maps.nc");
  REQUIRE(b.layers.size() == 3);
  const MapLayer* energy = b.layer("energy_to_target");
  REQUIRE(energy);
  CHECK(energy->kind == LayerValues::quantity);
  CHECK(energy->units == "J");
  CHECK(energy->raster_title == "energy to target");
  CHECK(energy->ramp == LayerRamp::diverging);
  CHECK(energy->long_name == "a test field of energy_to_target");
  const std::size_t p = a.grid.index(3, 2);
  CHECK(energy->values[p] == Approx(1000 + 300 + 100));
  CHECK(std::isnan(energy->values[a.grid.index(6, 0)]));
  CHECK(b.layer("deploy_time")->kind == LayerValues::utc_time);
  CHECK(b.layer("deploy_time")->values[p] == 1.5e9 + 900);
  CHECK(map_layer_raster_names(work / "maps.nc") == std::vector<std::string>{"deploy_time.tif", "energy_to_target.tif"});

  // Exported: one raster per titled layer, times in hours since the origin.
  const std::vector<ProductRaster> rasters = map_layer_rasters(b, origin);
  REQUIRE(rasters.size() == 2);
  CHECK(rasters[0].file == "deploy_time.tif");
  CHECK(rasters[0].raster.units == "h");
  CHECK(rasters[0].raster.bands[0].values[p] == Approx(900 / 3600.0));
  CHECK(rasters[0].raster.metadata.at("TIME_ORIGIN") == format_iso8601(origin));
  CHECK(rasters[1].file == "energy_to_target.tif");
  CHECK(rasters[1].raster.units == "J");
  CHECK(rasters[1].raster.bands[0].description == "energy to target");
  CHECK(rasters[1].raster.bands[0].values[p] == Approx(1400));
  CHECK(rasters[1].style.ramp == ColourRamp::diverging);
  // A diverging ramp is symmetric about zero, over the finite values.
  CHECK(rasters[1].style.max == Approx(1000 + 400 + 200));
  CHECK(rasters[1].style.min == Approx(-(1000 + 400 + 200)));
}
