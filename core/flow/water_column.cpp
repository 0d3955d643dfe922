#include "core/flow/water_column.hpp"

#include <algorithm>

namespace tideplan {

void layer_weights(const CurrentLayer& layer, const double* fractions, int layers,
                   double water_depth_m, double* weights, const double* centres) {
  std::fill(weights, weights + layers, 0.0);
  switch (layer.kind) {
    case CurrentLayer::Kind::surface: weights[0] = 1; return;
    case CurrentLayer::Kind::depth_average:
      for (int k = 0; k < layers; ++k) weights[k] = fractions[k];
      return;
    case CurrentLayer::Kind::depth: break;
  }
  // Layer centres as depths below the surface.
  double top = 0, previous_centre = 0;
  for (int k = 0; k < layers; ++k) {
    const double centre = (centres ? centres[k] : top + 0.5 * fractions[k]) * water_depth_m;
    if (layer.depth_m <= centre) {
      if (k == 0) {
        weights[0] = 1;
      } else {
        const double w = (layer.depth_m - previous_centre) / (centre - previous_centre);
        weights[k - 1] = 1 - w;
        weights[k] = w;
      }
      return;
    }
    previous_centre = centre;
    top += fractions[k];
  }
  weights[layers - 1] = 1;
}

}  // namespace tideplan
