#include "io/geo/polygon_raster.hpp"

#include <gdal_alg.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>
#include <ogrsf_frmts.h>

#include <algorithm>
#include <memory>

#include "core/errors.hpp"
#include "io/gdal_drivers.hpp"

namespace tideplan {
namespace {

struct DatasetCloser {
  void operator()(GDALDataset* d) const { GDALClose(d); }
};
using DatasetPtr = std::unique_ptr<GDALDataset, DatasetCloser>;

DatasetPtr open_vector(const std::filesystem::path& file, const std::string& key) {
  register_gdal_drivers();
  DatasetPtr ds(static_cast<GDALDataset*>(GDALOpenEx(file.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY, nullptr, nullptr, nullptr)));
  if (!ds) throw InputError(key + ": " + file.string() + ": not a vector file GDAL/OGR can read (expected GeoJSON, GeoPackage or Shapefile)");
  if (ds->GetLayerCount() == 0) throw InputError(key + ": " + file.string() + ": holds no layer of polygons");
  return ds;
}

// The polygons of every layer burnt (1) into a MEM raster of width x height cells whose
// north-west corner is (west, north); GDAL reprojects each layer from its own CRS.
DatasetPtr burn_polygons(GDALDataset& vec, int width, int height, double west, double north, double cell,
                         const std::string& crs_wkt, const std::filesystem::path& file, const std::string& key) {
  GDALDriver* mem = GetGDALDriverManager()->GetDriverByName("MEM");
  DatasetPtr ras(mem->Create("", width, height, 1, GDT_Byte, nullptr));
  double transform[6] = {west, cell, 0, north, 0, -cell};
  ras->SetGeoTransform(transform);
  ras->SetProjection(crs_wkt.c_str());
  std::vector<OGRLayerH> layers;
  for (int k = 0; k < vec.GetLayerCount(); ++k) layers.push_back(OGRLayer::ToHandle(vec.GetLayer(k)));
  int band = 1;
  std::vector<double> burn(layers.size(), 1.0);
  const CPLErr err = GDALRasterizeLayers(GDALDataset::ToHandle(ras.get()), 1, &band, static_cast<int>(layers.size()),
                                         layers.data(), nullptr, nullptr, burn.data(), nullptr, nullptr, nullptr);
  if (err != CE_None) throw InputError(key + ": " + file.string() + ": GDAL could not rasterize it (" + CPLGetLastErrorMsg() + ")");
  return ras;
}

// Distance (m) from every cell centre to the nearest cell whose value is `value`.
std::vector<float> proximity(GDALDataset& ras, int value, double max_distance_m) {
  const int w = ras.GetRasterXSize(), h = ras.GetRasterYSize();
  GDALDriver* mem = GetGDALDriverManager()->GetDriverByName("MEM");
  DatasetPtr out(mem->Create("", w, h, 1, GDT_Float32, nullptr));
  double gt[6];
  ras.GetGeoTransform(gt);
  out->SetGeoTransform(gt);
  const std::string values = "VALUES=" + std::to_string(value), maxdist = "MAXDIST=" + std::to_string(max_distance_m),
                    nodata = "NODATA=" + std::to_string(max_distance_m);
  const char* opts[] = {values.c_str(), "DISTUNITS=GEO", maxdist.c_str(), nodata.c_str(), nullptr};
  if (GDALComputeProximity(ras.GetRasterBand(1), out->GetRasterBand(1), const_cast<char**>(opts), nullptr, nullptr) != CE_None)
    throw std::runtime_error(std::string("GDAL proximity: ") + CPLGetLastErrorMsg());
  std::vector<float> d(std::size_t(w) * h);
  if (out->GetRasterBand(1)->RasterIO(GF_Read, 0, 0, w, h, d.data(), w, h, GDT_Float32, 0, 0) != CE_None)
    throw std::runtime_error("reading the proximity raster");
  return d;
}

}  // namespace

std::vector<std::uint8_t> rasterize_polygons(const std::filesystem::path& file, const PlaneGrid& g,
                                             const std::string& crs_wkt, const std::string& key) {
  DatasetPtr vec = open_vector(file, key);
  // GDAL rasters run north to south: row 0 is tideplan's top row j = ny - 1.
  DatasetPtr ras = burn_polygons(*vec, g.nx, g.ny, g.x0_m - 0.5 * g.dx_m, g.y_max_m() + 0.5 * g.dy_m, g.dx_m, crs_wkt,
                                 file, key);
  std::vector<std::uint8_t> rows(g.size());
  if (ras->GetRasterBand(1)->RasterIO(GF_Read, 0, 0, g.nx, g.ny, rows.data(), g.nx, g.ny, GDT_Byte, 0, 0) != CE_None)
    throw std::runtime_error("reading the rasterized " + key);
  std::vector<std::uint8_t> out(g.size());
  for (int j = 0; j < g.ny; ++j)
    std::copy_n(rows.begin() + std::size_t(g.ny - 1 - j) * g.nx, g.nx, out.begin() + g.index(0, j));
  return out;
}

std::vector<float> polygon_clearance(const std::filesystem::path& file, const PlaneGrid& g, const std::string& crs_wkt,
                                     const std::string& key, double max_distance_m) {
  DatasetPtr vec = open_vector(file, key);
  // An odd number of fine cells per grid cell puts every node at a fine cell's centre; 9 of
  // them (11 m at 100 m) unless the raster would pass 40 million cells.
  int fine = 9;
  while (fine > 1 && double(g.nx) * g.ny * fine * fine > 4e7) fine -= 2;
  const double cell = g.dx_m / fine;
  const int w = g.nx * fine, h = g.ny * fine;
  DatasetPtr ras = burn_polygons(*vec, w, h, g.x0_m - 0.5 * g.dx_m, g.y_max_m() + 0.5 * g.dy_m, cell, crs_wkt, file, key);
  std::vector<std::uint8_t> land(std::size_t(w) * h);
  if (ras->GetRasterBand(1)->RasterIO(GF_Read, 0, 0, w, h, land.data(), w, h, GDT_Byte, 0, 0) != CE_None)
    throw std::runtime_error("reading the rasterized " + key);
  const std::vector<float> to_land = proximity(*ras, 1, max_distance_m), to_water = proximity(*ras, 0, max_distance_m);
  // Distances run between cell centres; the boundary lies half a fine cell short of them.
  std::vector<float> out(g.size());
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const std::size_t c = std::size_t((g.ny - 1 - j) * fine + fine / 2) * w + std::size_t(i * fine + fine / 2);
      const double d = land[c] ? -(to_water[c] - 0.5 * cell) : to_land[c] - 0.5 * cell;
      out[g.index(i, j)] = static_cast<float>(std::clamp(d, -max_distance_m, max_distance_m));
    }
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
