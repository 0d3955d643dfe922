#include "io/exports/geotiff_writer.hpp"

#include <cpl_string.h>
#include <gdal_priv.h>

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "io/atomic_output.hpp"
#include "io/gdal_drivers.hpp"

namespace tideplan {
namespace {

struct DatasetCloser {
  void operator()(GDALDataset* d) const { GDALClose(d); }
};
using Dataset = std::unique_ptr<GDALDataset, DatasetCloser>;

// Overviews down to about 64 cells across, at least one, so that QGIS and web viewers
// always find the pyramid a COG promises.
int overview_count(const PlaneGrid& g) {
  int n = 0;
  for (int size = std::max(g.nx, g.ny); size > 64; size /= 2) ++n;
  return std::max(n, 1);
}

}  // namespace

std::vector<double> north_up_geotransform(const PlaneGrid& g) {
  // Corners of the cells whose centres are the grid nodes.
  return {g.x0_m - 0.5 * g.dx_m, g.dx_m, 0.0, g.y_max_m() + 0.5 * g.dy_m, 0.0, -g.dy_m};
}

void write_cloud_optimized_geotiff(const std::filesystem::path& path, const GeoRaster& r) {
  register_gdal_drivers();
  const PlaneGrid& g = r.grid;
  if (r.bands.empty()) throw std::logic_error("write_cloud_optimized_geotiff: no band for " + path.string());
  GDALDriver* mem = GetGDALDriverManager()->GetDriverByName("MEM");
  GDALDriver* cog = GetGDALDriverManager()->GetDriverByName("COG");
  if (!mem || !cog) throw std::runtime_error("GDAL has no MEM or COG driver (GDAL >= 3.1 needed)");
  Dataset src(mem->Create("", g.nx, g.ny, static_cast<int>(r.bands.size()), GDT_Float32, nullptr));
  if (!src) throw std::runtime_error("GDAL MEM: cannot create a " + std::to_string(g.nx) + " x " + std::to_string(g.ny) + " raster");
  std::vector<double> gt = north_up_geotransform(g);
  src->SetGeoTransform(gt.data());
  if (!r.crs_wkt.empty()) src->SetProjection(r.crs_wkt.c_str());
  src->SetMetadataItem("AREA_OR_POINT", "Area");
  for (const auto& [k, v] : r.metadata) src->SetMetadataItem(k.c_str(), v.c_str());
  std::vector<float> row(g.nx);
  for (std::size_t b = 0; b < r.bands.size(); ++b) {
    const RasterBand& band = r.bands[b];
    if (band.values.size() != g.size())
      throw std::logic_error("write_cloud_optimized_geotiff: band " + std::to_string(b + 1) + " of " +
                             path.string() + " does not match the grid");
    GDALRasterBand* out = src->GetRasterBand(static_cast<int>(b) + 1);
    out->SetNoDataValue(std::numeric_limits<double>::quiet_NaN());
    out->SetDescription(band.description.c_str());
    const auto own = band.metadata.find("UNITS");  // a band of other units than the rest
    out->SetUnitType(own != band.metadata.end() ? own->second.c_str() : r.units.c_str());
    for (const auto& [k, v] : band.metadata) out->SetMetadataItem(k.c_str(), v.c_str());
    for (int line = 0; line < g.ny; ++line) {
      const int j = g.ny - 1 - line;  // the file's first line is the northernmost row
      for (int i = 0; i < g.nx; ++i) row[i] = band.values[g.index(i, j)];
      if (out->RasterIO(GF_Write, 0, line, g.nx, 1, row.data(), g.nx, 1, GDT_Float32, 0, 0) != CE_None)
        throw std::runtime_error("GDAL MEM: cannot write band " + std::to_string(b + 1));
    }
  }
  AtomicOutput file(path);
  CPLStringList options;
  options.SetNameValue("COMPRESS", "DEFLATE");
  options.SetNameValue("PREDICTOR", "FLOATING_POINT");
  options.SetNameValue("BLOCKSIZE", "128");
  options.SetNameValue("OVERVIEWS", "IGNORE_EXISTING");
  options.SetNameValue("OVERVIEW_COUNT", std::to_string(overview_count(g)).c_str());
  options.SetNameValue("OVERVIEW_RESAMPLING", r.overview_resampling.c_str());
  options.SetNameValue("NUM_THREADS", "1");  // shared machines; these rasters are small
  {
    Dataset done(cog->CreateCopy(file.temporary().c_str(), src.get(), FALSE, options.List(), nullptr, nullptr));
    if (!done) throw std::runtime_error(path.string() + ": GDAL COG driver: " + CPLGetLastErrorMsg());
  }
  file.commit();
}

}  // namespace tideplan
