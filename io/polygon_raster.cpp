#include "io/polygon_raster.hpp"

#include <gdal_alg.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>
#include <ogrsf_frmts.h>

#include <algorithm>
#include <memory>

#include "core/errors.hpp"

namespace tideplan {
namespace {

struct DatasetCloser {
  void operator()(GDALDataset* d) const { GDALClose(d); }
};
using DatasetPtr = std::unique_ptr<GDALDataset, DatasetCloser>;

DatasetPtr open_vector(const std::filesystem::path& file, const std::string& key) {
  GDALAllRegister();
  DatasetPtr ds(static_cast<GDALDataset*>(GDALOpenEx(file.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY, nullptr, nullptr, nullptr)));
  if (!ds) throw InputError(key + ": " + file.string() + ": not a vector file GDAL/OGR can read (expected GeoJSON, GeoPackage or Shapefile)");
  if (ds->GetLayerCount() == 0) throw InputError(key + ": " + file.string() + ": holds no layer of polygons");
  return ds;
}

}  // namespace

std::vector<std::uint8_t> rasterize_polygons(const std::filesystem::path& file, const PlaneGrid& g,
                                             const std::string& crs_wkt, const std::string& key) {
  DatasetPtr vec = open_vector(file, key);
  GDALDriver* mem = GetGDALDriverManager()->GetDriverByName("MEM");
  DatasetPtr ras(mem->Create("", g.nx, g.ny, 1, GDT_Byte, nullptr));
  // GDAL rasters run north to south: row 0 is tideplan's top row j = ny - 1.
  double transform[6] = {g.x0_m - 0.5 * g.dx_m, g.dx_m, 0, g.y_max_m() + 0.5 * g.dy_m, 0, -g.dy_m};
  ras->SetGeoTransform(transform);
  ras->SetProjection(crs_wkt.c_str());
  std::vector<OGRLayerH> layers;
  for (int k = 0; k < vec->GetLayerCount(); ++k) layers.push_back(OGRLayer::ToHandle(vec->GetLayer(k)));
  int band = 1;
  std::vector<double> burn(layers.size(), 1.0);
  // GDAL reprojects each layer from its own CRS to the raster's (the scenario CRS).
  const CPLErr err = GDALRasterizeLayers(GDALDataset::ToHandle(ras.get()), 1, &band, static_cast<int>(layers.size()),
                                         layers.data(), nullptr, nullptr, burn.data(), nullptr, nullptr, nullptr);
  if (err != CE_None) throw InputError(key + ": " + file.string() + ": GDAL could not rasterize it (" + CPLGetLastErrorMsg() + ")");
  std::vector<std::uint8_t> rows(g.size());
  if (ras->GetRasterBand(1)->RasterIO(GF_Read, 0, 0, g.nx, g.ny, rows.data(), g.nx, g.ny, GDT_Byte, 0, 0) != CE_None)
    throw std::runtime_error("reading the rasterized " + key);
  std::vector<std::uint8_t> out(g.size());
  for (int j = 0; j < g.ny; ++j)
    std::copy_n(rows.begin() + std::size_t(g.ny - 1 - j) * g.nx, g.nx, out.begin() + g.index(0, j));
  return out;
}

void geographic_extent(const std::filesystem::path& file, const std::string& key, double extent[4]) {
  DatasetPtr vec = open_vector(file, key);
  extent[0] = extent[2] = 1e300;
  extent[1] = extent[3] = -1e300;
  for (int k = 0; k < vec->GetLayerCount(); ++k) {
    OGRLayer* layer = vec->GetLayer(k);
    OGREnvelope e;
    if (layer->GetExtent(&e, TRUE) != OGRERR_NONE) continue;
    // A layer in any CRS: its bounds in lon/lat, densified along the edges, since a projected
    // rectangle's edges are curves in lon/lat. A layer without a CRS is taken as lon/lat.
    if (const OGRSpatialReference* srs = layer->GetSpatialRef()) {
      OGRSpatialReference source(*srs), wgs84;
      source.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
      wgs84.importFromEPSG(4326);
      wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
      std::unique_ptr<OGRCoordinateTransformation> to_geo(OGRCreateCoordinateTransformation(&source, &wgs84));
      double x0, y0, x1, y1;
      if (!to_geo || !to_geo->TransformBounds(e.MinX, e.MinY, e.MaxX, e.MaxY, &x0, &y0, &x1, &y1, 21))
        throw InputError(key + ": " + file.string() + ": layer '" + layer->GetName() +
                         "': its CRS cannot be transformed to lon/lat (" + CPLGetLastErrorMsg() + ")");
      e.MinX = x0, e.MinY = y0, e.MaxX = x1, e.MaxY = y1;
    }
    extent[0] = std::min(extent[0], e.MinX);
    extent[1] = std::max(extent[1], e.MaxX);
    extent[2] = std::min(extent[2], e.MinY);
    extent[3] = std::max(extent[3], e.MaxY);
  }
  if (extent[0] > extent[1]) throw InputError(key + ": " + file.string() + ": holds no polygons");
}

}  // namespace tideplan
