// Stage: value.nc + flow.nc + maps.nc -> the products for GIS analysts and operators:
// Cloud-Optimized GeoTIFFs with QGIS styles, tideplan.gpkg, waypoint CSV/KML per trajectory,
// export.json (best deployment, rendezvous plans, provenance), the QGIS project tideplan.qgs
// and the PNG figures
// (docs/artefacts.md, "Exports"; io/exports/export_products.hpp writes them).
#include "io/artefacts/artefact_names.hpp"
#include "io/artefacts/flow_artefact.hpp"
#include "io/exports/export_products.hpp"
#include "pipeline/stage/stage_main.hpp"

using namespace tideplan;
namespace fs = std::filesystem;
namespace names = tideplan::artefacts;

namespace {

void run(const StageContext& ctx) {
  const Scenario& s = ctx.scenario;
  export_products(s, read_values(s.artefact(names::kValue)), read_flow(s.artefact(names::kFlow)),
                  read_maps(s.artefact(names::kMaps)));
}

StageFiles files(const Scenario& s) {
  StageFiles io{{s.artefact(names::kValue), s.artefact(names::kFlow), s.artefact(names::kMaps)}, {}};
  for (const auto& n : exported_rasters(s, map_layer_raster_names(s.artefact(names::kMaps)))) {
    io.outputs.push_back(s.artefact(n));
    io.outputs.push_back(s.artefact(fs::path(n).replace_extension(".qml").string()));
  }
  io.outputs.push_back(s.artefact(names::kGeoPackage));
  io.outputs.push_back(s.artefact(names::kExportSummary));
  io.outputs.push_back(s.artefact(names::kQgisProject));
  if (s.exports.figures) io.outputs.push_back(s.artefact(names::kFiguresCheck));
  return io;
}

}  // namespace

int main(int argc, char** argv) {
  return run_stage(argc, argv, {"tideplan-export",
                                "GeoTIFFs, GeoPackage, waypoints, export.json and figures from value.nc, flow.nc and maps.nc",
                                nullptr, run, files});
}
