#include "io/exports/ogr_layer.hpp"

#include <cmath>
#include <ctime>
#include <stdexcept>

namespace tideplan {

OgrLayer::OgrLayer(GDALDataset& ds, const std::string& name, OGRwkbGeometryType type, OGRSpatialReference& srs,
                   const std::vector<std::pair<std::string, OGRFieldType>>& fields)
    : name_(name) {
  layer_ = ds.CreateLayer(name.c_str(), &srs, type, nullptr);
  if (!layer_) throw std::runtime_error("GeoPackage: cannot create layer " + name + ": " + CPLGetLastErrorMsg());
  for (const auto& [n, t] : fields) {
    OGRFieldDefn f(n.c_str(), t);
    if (layer_->CreateField(&f) != OGRERR_NONE) throw std::runtime_error("GeoPackage: field " + n + " of " + name);
  }
}

void OgrLayer::add(OGRFeature* f) {
  const OGRErr e = layer_->CreateFeature(f);
  delete f;
  if (e != OGRERR_NONE) throw std::runtime_error("GeoPackage: cannot write a feature of " + name_);
}

void set_time(OGRFeature* f, const char* field, UtcSeconds t) {
  if (!std::isfinite(t)) return;
  const std::time_t whole = static_cast<std::time_t>(std::floor(t));
  std::tm tm{};
  gmtime_r(&whole, &tm);
  f->SetField(field, tm.tm_year + 1900, tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min,
              static_cast<float>(tm.tm_sec + (t - whole)), 100);  // 100: UTC
}

void set_number(OGRFeature* f, const char* field, double v) {
  if (std::isfinite(v)) f->SetField(field, v);
}

}  // namespace tideplan
