#include "io/exports/geopackage_styles.hpp"

#include <ogrsf_frmts.h>

#include <stdexcept>

namespace tideplan {

void write_layer_styles(GDALDataset& gpkg, const std::vector<VectorLayerStyle>& styles) {
  // The columns QGIS creates itself when it saves a style into a GeoPackage.
  OGRLayer* table = gpkg.CreateLayer("layer_styles", nullptr, wkbNone, nullptr);
  if (!table) throw std::runtime_error(std::string("GeoPackage: cannot create layer_styles: ") + CPLGetLastErrorMsg());
  const std::pair<const char*, OGRFieldType> columns[] = {
      {"f_table_catalog", OFTString}, {"f_table_schema", OFTString}, {"f_table_name", OFTString},
      {"f_geometry_column", OFTString}, {"styleName", OFTString},     {"styleQML", OFTString},
      {"styleSLD", OFTString},         {"useAsDefault", OFTInteger}, {"description", OFTString},
      {"owner", OFTString},            {"ui", OFTString},            {"update_time", OFTDateTime}};
  for (const auto& [name, type] : columns) {
    OGRFieldDefn f(name, type);
    if (type == OFTInteger) f.SetSubType(OFSTBoolean);
    if (table->CreateField(&f) != OGRERR_NONE) throw std::runtime_error(std::string("GeoPackage: layer_styles.") + name);
  }
  for (const VectorLayerStyle& s : styles) {
    OGRFeature f(table->GetLayerDefn());
    f.SetField("f_table_catalog", "");
    f.SetField("f_table_schema", "");  // QGIS looks rows up with f_table_schema = ''
    f.SetField("f_table_name", s.layer.c_str());
    f.SetField("f_geometry_column", "geom");
    f.SetField("styleName", s.layer.c_str());
    f.SetField("styleQML", s.qml().c_str());
    f.SetField("styleSLD", "");
    f.SetField("useAsDefault", 1);
    f.SetField("description", ("tideplan: " + s.description).c_str());
    f.SetField("owner", "");
    f.SetField("ui", "");
    if (table->CreateFeature(&f) != OGRERR_NONE) throw std::runtime_error("GeoPackage: cannot write the style of " + s.layer);
  }
}

}  // namespace tideplan
