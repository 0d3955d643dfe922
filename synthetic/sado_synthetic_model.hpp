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

// InputError when the land mask cannot be read or does not cover the model box.
SadoSyntheticModel build_sado_model(const std::filesystem::path& land_mask, double resolution_m);

}  // namespace tideplan
