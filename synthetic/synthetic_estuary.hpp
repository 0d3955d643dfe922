#pragma once
// The static part of a synthetic estuary model on a curvilinear grid: which cells are water,
// which lie inside the estuary (behind the mouth), the open-sea and river boundaries, and a
// stated bathymetry (docs/synthetic-forecast.md). Plane coordinates in metres throughout.
#include <complex>
#include <cstdint>
#include <vector>

#include "core/grid/curvilinear_grid.hpp"

namespace tideplan {

// A dredged/natural channel: depth and Gaussian half-width interpolated along a polyline.
struct ChannelVertex {
  std::complex<double> at;
  double depth_m = 0, half_width_m = 0;
};
using Channel = std::vector<ChannelVertex>;

struct EstuaryLayout {
  std::complex<double> mouth_a, mouth_b;  // a segment across the mouth; both ends on land
  std::complex<double> inside_seed;       // any point of the estuary's water
  std::complex<double> river_end;         // where the river enters through the grid's edge
  double river_reach_m = 1500;            // edge cells this close to river_end carry the river
  std::vector<Channel> channels;
  // Bed depth (m below mean sea level) away from channels: inside, intertidal flats at the
  // shore deepening to banks; outside, a shelf sloping from the beach.
  double flat_shore_depth_m = -1.0, bank_depth_m = 4.0, flat_scale_m = 500;
  double shelf_shore_depth_m = 3.0, shelf_slope = 0.004;
};

enum class CellKind : std::uint8_t { inactive = 0, water = 1, open_sea = 2, river = 3 };

struct EstuaryCells {
  std::vector<CellKind> kind;
  std::vector<std::uint8_t> modelled;   // inside the model's box (land or water)
  std::vector<std::uint8_t> inside;     // estuary side of the mouth
  std::vector<double> bed_depth_m;      // positive down from mean sea level (Delft3D DPS0)
  std::vector<double> land_distance_m;  // by water, centre to the nearest land centre
  std::complex<double> mouth_centre;
  bool active(std::size_t k) const { return kind[k] != CellKind::inactive; }
};

// `land` and `modelled` per cell (modelled = 0: outside the model's box, neither land nor sea).
// Throws std::invalid_argument when the mouth segment does not separate the estuary from the sea.
// `shore_distance_m` per cell, when given, sets the base depth (a smooth distance to the
// real shoreline); otherwise the distance by water between cell centres does.
EstuaryCells build_estuary(const CurvilinearGrid& grid, const std::vector<std::uint8_t>& land,
                           const std::vector<std::uint8_t>& modelled, const EstuaryLayout& layout,
                           const std::vector<double>& shore_distance_m = {});

// Whether the straight path between two points crosses segment a-b.
bool segments_cross(std::complex<double> p, std::complex<double> q, std::complex<double> a, std::complex<double> b);

}  // namespace tideplan
