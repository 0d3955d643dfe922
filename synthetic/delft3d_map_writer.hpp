#pragma once
// Writes a Delft3D-FLOW map file in the layout tideplan's ingest reads (docs/artefacts.md,
// "Delft3D-FLOW map layout"): XZ/YZ, XCOR/YCOR, ALFAS, KCS, DPS0, and per time U1/V1 (grid
// directions, staggered; one per layer with THICK when `layers` has several), KFU/KFV, S1. Written under a temporary name, renamed on commit().
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/clock.hpp"
#include "synthetic/continuity_currents.hpp"
#include "synthetic/vertical_structure.hpp"
#include "io/atomic_output.hpp"
#include "io/netcdf_file.hpp"

namespace tideplan {

struct Delft3DMapGrid {
  int m = 0, n = 0;
  std::vector<double> xz, yz, xcor, ycor;  // degrees east / north, [n][m]
  std::vector<double> alfas_deg;           // true east to xi, counter-clockwise
  std::vector<int> kcs;
  std::vector<double> dps0_m;
};

class Delft3DMapWriter {
 public:
  // `epoch` is the time units' origin ("seconds since 2018-09-10 00:00:00"); `attributes`
  // are global attributes (source, comment, ...).
  Delft3DMapWriter(const std::filesystem::path& path, const Delft3DMapGrid& grid, std::size_t times,
                   UtcSeconds epoch, const std::map<std::string, std::string>& attributes,
                   const VerticalStructure& layers = {});
  void write_step(std::size_t index, UtcSeconds t, double level_m, const StaggeredFlow& flow);
  void commit();

 private:
  AtomicOutput output_;
  NcFile nc_;
  int m_, n_;
  UtcSeconds epoch_;
  std::vector<double> times_written_;
  std::vector<int> active_;
  VerticalStructure layers_;
};

}  // namespace tideplan
