#pragma once
// The synthetic forecast in layers (docs/synthetic-forecast.md, "Layers"): sigma layers of equal
// thickness, each face's depth-averaged current U times a boundary-layer profile, plus an
// estuarine exchange flow along the seaward direction, out at the surface and in at the bed:
//   u_k = U P(z_k) + E h/(h + h_E) X(z_k) seaward,
// z_k the layer centre's height above the bed over the water depth h, P(z) = z^a scaled so that
// its layer average is 1 (a = 1/7, the power law of a rough turbulent boundary layer), X(z) =
// 2 z - 1 less its layer average (0: the exchange carries no net water). The layers' average is
// U exactly, so a depth-averaged ingest of the layered file reads the 2-D forecast; near the
// bed the exchange runs up-estuary against a weak ebb.
#include <vector>

#include "synthetic/continuity_currents.hpp"

namespace tideplan {

struct VerticalStructure {
  int layers = 1;                  // 1: the depth-averaged current alone
  double profile_exponent = 1.0 / 7;
  double exchange_speed_mps = 0.15;  // E: surface outflow of a deep channel
  double exchange_depth_m = 5;       // h_E: half strength at this depth; flats carry little

  // Thickness of each layer as a fraction of the water column, surface first (Delft3D THICK).
  std::vector<double> thickness() const;
  // Factors P(z_k) and X(z_k) of each layer, surface first.
  std::vector<double> profile() const;
  std::vector<double> exchange() const;
  // The current of layer k (surface first) at every face of `flow`, along +xi (`u`) or +eta.
  void layer_currents(const StaggeredFlow& flow, int k, std::vector<float>& u, std::vector<float>& v) const;
};

}  // namespace tideplan
