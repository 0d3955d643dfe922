#pragma once
// Opening what the product wrote with GDAL, as a GIS analyst's tools would: a dataset closed
// when it goes out of scope, and a test failure naming the file when GDAL cannot open it.
#include <catch2/catch.hpp>
#include <gdal_priv.h>

#include <filesystem>
#include <memory>

namespace tideplan::test {

struct GdalCloser {
  void operator()(GDALDataset* d) const { GDALClose(d); }
};
using Dataset = std::unique_ptr<GDALDataset, GdalCloser>;

inline Dataset open_raster(const std::filesystem::path& p) {
  GDALAllRegister();
  Dataset d(static_cast<GDALDataset*>(GDALOpen(p.c_str(), GA_ReadOnly)));
  INFO(p);
  REQUIRE(d);
  return d;
}

inline Dataset open_vectors(const std::filesystem::path& p) {
  GDALAllRegister();
  Dataset d(static_cast<GDALDataset*>(GDALOpenEx(p.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY, nullptr, nullptr, nullptr)));
  INFO(p);
  REQUIRE(d);
  return d;
}

inline Dataset open_vectors_or_raster(const std::filesystem::path& p) {
  GDALAllRegister();
  Dataset d(static_cast<GDALDataset*>(GDALOpenEx(p.c_str(), GDAL_OF_RASTER | GDAL_OF_VECTOR | GDAL_OF_READONLY,
                                                 nullptr, nullptr, nullptr)));
  INFO(p);
  REQUIRE(d);
  return d;
}

}  // namespace tideplan::test
