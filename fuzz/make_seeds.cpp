// Writes the small seed files of the model-reader fuzz targets: one file of each layout from
// the test fixtures (tests/support/model_fixtures.hpp), 24 x 30 cells, six times.
#include <cstdio>
#include <filesystem>

#include "tests/support/model_fixtures.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_seeds FOLDER\n");
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  using namespace tideplan::test;
  ModelFixture f;
  f.times_s = every_10min(1);
  f.land = [](int r, int c) { return r < 3 && c < 4; };
  for (const char* layout : {"delft3d", "roms", "cf"}) std::filesystem::create_directories(dir / layout);
  write_delft3d((dir / "delft3d" / "seed.nc").string(), f);
  write_roms((dir / "roms" / "seed.nc").string(), f);
  write_cf((dir / "cf" / "seed.nc").string(), f);
  return 0;
}
