#pragma once
// tideplan.qgs: a QGIS project beside the products that opens every raster and GeoPackage
// layer with its style, in groups (plans, rendezvous, decision maps, the value function per
// departure, inputs), in the scenario's CRS and extent, with the temporal controller set to
// the trajectories' time span. Plain XML of QGIS 3.22's format: no QGIS at build or run time.
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "core/clock.hpp"
#include "core/grid/plane_grid.hpp"

namespace tideplan {

struct ProjectLayer {
  std::string name;     // as the layers panel shows it
  std::string source;   // relative to the project's folder: "time_to_target.tif", "tideplan.gpkg|layername=target"
  bool raster = true;   // GDAL raster, else an OGR vector layer
  std::string geometry; // vectors: Point, Line or Polygon
  std::string style;    // the layer's style elements (<pipe> for rasters; renderer, labels, ... for vectors)
  bool labels = false;
  bool visible = true;
  // Rasters shown only while the temporal controller is in [from, to) (both finite).
  UtcSeconds from = std::numeric_limits<double>::quiet_NaN(), to = from;
};

struct ProjectGroup {
  std::string name;
  std::vector<ProjectLayer> layers;  // top first
  bool expanded = true;
};

struct QgisProject {
  std::string title, note;  // note: the project's abstract (that the forecast is synthetic, provenance)
  std::string crs_wkt;
  PlaneGrid grid;           // the extent is its cells'
  std::vector<ProjectGroup> groups;  // top first
  UtcSeconds time_from = 0, time_to = 0;  // the temporal controller's range
};

// Atomically (temporary name, then rename).
void write_qgis_project(const std::filesystem::path& path, const QgisProject& project);

}  // namespace tideplan
