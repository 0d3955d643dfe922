#pragma once
// The QGIS style of every layer of tideplan.gpkg, so that a GIS analyst who opens the
// GeoPackage (or tideplan.qgs) sees trajectories by plan and role with arrows, points coloured
// by time, isochrones labelled with their level, the target's disc, departure marks and
// semi-transparent rendezvous bands instead of QGIS's random thin colours.
#include <string>
#include <vector>

#include "io/exports/geopackage_writer.hpp"

namespace tideplan {

struct VectorLayerStyle {
  std::string layer;        // the GeoPackage table
  std::string geometry;     // QGIS's geometry kind: Point, Line or Polygon
  std::string description;  // one line for the analyst (layer_styles.description)
  std::string body;         // <renderer-v2>, <labeling>, <temporal>: the children of <qgis> or <maplayer>
  bool labels = false;
  std::string qml() const;  // a whole .qml document
};

// One style per layer that write_geopackage writes for `v`, in its layer order.
std::vector<VectorLayerStyle> vector_layer_styles(const VectorProducts& v);

}  // namespace tideplan
