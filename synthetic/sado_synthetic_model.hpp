#pragma once
// Puts the synthetic Sado model together: the curvilinear grid laid over the model box in
// the projected plane (EPSG:32629), land cells from the GSHHG land mask, the geography of
// core/sado_estuary projected, and the Delft3D map grid (lon/lat, ALFAS, KCS, DPS0).
#include <filesystem>
#include <optional>

#include "core/grid/curvilinear_grid.hpp"
#include "synthetic/sado_estuary.hpp"
#include "synthetic/synthetic_estuary.hpp"
#include "synthetic/delft3d_map_writer.hpp"

namespace tideplan {

struct SadoSyntheticModel {
  std::optional<CurvilinearGrid> grid;
  EstuaryCells cells;
  Delft3DMapGrid map_grid;
  SadoGeography geography;
  double mean_spacing_m = 0;  // over active cells
};

inline constexpr const char* kSadoModelCrs = "EPSG:32629";

// Cells of the full computational rectangle at `resolution_m`, before it is cropped to the
// model box: what build_sado_model allocates, computed without allocating (for the memory
// check of tideplan-synth-forecast).
double sado_model_full_cells(double resolution_m);
// Measured peak memory: ~330 bytes per cell of the full rectangle at 100 m and 50 m (97 and
// 215 MB), the sparse factorisation growing a little faster than the grid: 512 with margin.
inline constexpr double kSadoModelBytesPerCell = 512;

// InputError when the land mask cannot be read or does not cover the model box.
SadoSyntheticModel build_sado_model(const std::filesystem::path& land_mask, double resolution_m);

}  // namespace tideplan
