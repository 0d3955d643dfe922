#include "io/exports/raster_contours.hpp"

#include <gdal_alg.h>
#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "io/exports/geotiff_writer.hpp"
#include "io/gdal_drivers.hpp"

namespace tideplan {
namespace {

// GDAL's contour generator compares against a nodata number; NaN compares unequal to itself,
// so unreachable cells get a value no level can take.
constexpr double kNoData = -1.0e30;

struct Closer {
  void operator()(GDALDataset* d) const { GDALClose(d); }
};
using Dataset = std::unique_ptr<GDALDataset, Closer>;

template <class T>
Dataset memory_raster(const PlaneGrid& g, GDALDataType type, const std::vector<T>& values, T nan_as) {
  register_gdal_drivers();
  GDALDriver* mem = GetGDALDriverManager()->GetDriverByName("MEM");
  Dataset ds(mem->Create("", g.nx, g.ny, 1, type, nullptr));
  std::vector<double> gt = north_up_geotransform(g);
  ds->SetGeoTransform(gt.data());
  std::vector<T> row(g.nx);
  for (int line = 0; line < g.ny; ++line) {
    const int j = g.ny - 1 - line;
    for (int i = 0; i < g.nx; ++i) {
      const T v = values[g.index(i, j)];
      row[i] = std::isnan(double(v)) ? nan_as : v;
    }
    if (ds->GetRasterBand(1)->RasterIO(GF_Write, 0, line, g.nx, 1, row.data(), g.nx, 1, type, 0, 0) != CE_None)
      throw std::runtime_error("GDAL MEM: cannot write a contour raster");
  }
  return ds;
}

Dataset memory_layer_dataset() {
  GDALDriver* mem = GetGDALDriverManager()->GetDriverByName("Memory");
  if (!mem) throw std::runtime_error("GDAL has no Memory vector driver");
  return Dataset(mem->Create("", 0, 0, 0, GDT_Unknown, nullptr));
}

}  // namespace

std::vector<ContourFeature> contour_features(const PlaneGrid& g, const std::vector<float>& values,
                                             const std::vector<double>& levels, bool polygons) {
  std::vector<ContourFeature> out;
  if (levels.empty()) return out;
  Dataset raster = memory_raster<float>(g, GDT_Float32, values, static_cast<float>(kNoData));
  Dataset vectors = memory_layer_dataset();
  OGRLayer* layer = vectors->CreateLayer("contours", nullptr, polygons ? wkbMultiPolygon : wkbLineString, nullptr);
  OGRFieldDefn id("id", OFTInteger), lo("level_min", OFTReal), hi("level_max", OFTReal);
  layer->CreateField(&id);
  layer->CreateField(&lo);
  layer->CreateField(&hi);
  std::string fixed;
  for (double v : levels) {
    if (!fixed.empty()) fixed += ',';
    fixed += std::to_string(v);
  }
  CPLStringList options;
  options.SetNameValue("FIXED_LEVELS", fixed.c_str());
  options.SetNameValue("NODATA", std::to_string(kNoData).c_str());
  options.SetNameValue("ID_FIELD", "0");
  if (polygons) {
    options.SetNameValue("POLYGONIZE", "YES");
    options.SetNameValue("ELEV_FIELD_MIN", "1");
    options.SetNameValue("ELEV_FIELD_MAX", "2");
  } else {
    options.SetNameValue("ELEV_FIELD", "1");
  }
  if (GDALContourGenerateEx(raster->GetRasterBand(1), OGRLayer::ToHandle(layer), options.List(), nullptr, nullptr) != CE_None)
    throw std::runtime_error(std::string("GDAL contour generation failed: ").append(CPLGetLastErrorMsg()));
  layer->ResetReading();
  for (auto& f : *layer) {
    ContourFeature c;
    c.level_min = f->GetFieldAsDouble(1);
    c.level_max = polygons ? f->GetFieldAsDouble(2) : c.level_min;
    if (!f->GetGeometryRef() || f->GetGeometryRef()->IsEmpty()) continue;
    c.geometry.reset(f->StealGeometry());
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<std::unique_ptr<OGRGeometry>> mask_polygons(const PlaneGrid& g, const std::vector<std::uint8_t>& mask) {
  std::vector<std::unique_ptr<OGRGeometry>> out;
  Dataset raster = memory_raster<std::uint8_t>(g, GDT_Byte, mask, 0);
  Dataset vectors = memory_layer_dataset();
  OGRLayer* layer = vectors->CreateLayer("mask", nullptr, wkbPolygon, nullptr);
  OGRFieldDefn value("value", OFTInteger);
  layer->CreateField(&value);
  GDALRasterBand* band = raster->GetRasterBand(1);
  // The band masks itself: zero cells make no polygon.
  if (GDALPolygonize(band, band, OGRLayer::ToHandle(layer), 0, nullptr, nullptr, nullptr) != CE_None)
    throw std::runtime_error(std::string("GDAL polygonize failed: ") + CPLGetLastErrorMsg());
  layer->ResetReading();
  for (auto& f : *layer)
    if (f->GetFieldAsInteger(0) != 0 && f->GetGeometryRef()) out.emplace_back(f->StealGeometry());
  return out;
}

}  // namespace tideplan
