#pragma once
// What goes into tideplan.qgs: the rasters and GeoPackage layers export has just written,
// grouped the way an analyst reads them, and the note that says what the products are made
// from (a synthetic forecast, the forecast files and their checksums).
#include <string>
#include <vector>

#include "io/exports/export_provenance.hpp"
#include "io/exports/qgis_project.hpp"
#include "io/exports/qgis_style.hpp"
#include "io/exports/vector_styles.hpp"

namespace tideplan {

struct WrittenRaster {
  std::string file;                   // "time_to_target.tif"
  std::string title;                  // band 1's description
  RasterStyle style;                  // of band 1
  std::vector<UtcSeconds> departures; // value rasters: the departure time of each band; else empty
};

QgisProject export_project(const ExportProvenance& prov, const VectorProducts& vectors,
                           const std::vector<VectorLayerStyle>& vector_styles, const std::vector<WrittenRaster>& rasters);

}  // namespace tideplan
