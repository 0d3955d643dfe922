#pragma once
// The `layer_styles` table of a GeoPackage, QGIS's convention for a layer's default style:
// QGIS applies a row whose f_table_name is the layer and useAsDefault is true when it opens
// the layer, so tideplan.gpkg looks right even when opened without tideplan.qgs.
#include <gdal_priv.h>

#include <vector>

#include "io/exports/vector_styles.hpp"

namespace tideplan {

void write_layer_styles(GDALDataset& gpkg, const std::vector<VectorLayerStyle>& styles);

}  // namespace tideplan
