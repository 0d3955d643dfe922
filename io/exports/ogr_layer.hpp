#pragma once
// A vector layer being written with OGR, and the field setters every GeoPackage layer uses.
#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include <string>
#include <utility>
#include <vector>

#include "core/clock.hpp"

namespace tideplan {

struct GdalCloser {
  void operator()(GDALDataset* d) const { GDALClose(d); }
};

// Throws std::runtime_error naming the layer when OGR refuses a layer, field or feature.
class OgrLayer {
 public:
  OgrLayer(GDALDataset& ds, const std::string& name, OGRwkbGeometryType type, OGRSpatialReference& srs,
           const std::vector<std::pair<std::string, OGRFieldType>>& fields);
  OGRFeature* feature() { return new OGRFeature(layer_->GetLayerDefn()); }
  void add(OGRFeature* f);  // takes ownership

 private:
  std::string name_;
  OGRLayer* layer_ = nullptr;
};

// A UTC date-time field; left unset (null) when `t` is not finite.
void set_time(OGRFeature* f, const char* field, UtcSeconds t);
// Left unset (null) when `v` is not finite.
void set_number(OGRFeature* f, const char* field, double v);

}  // namespace tideplan
