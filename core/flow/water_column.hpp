#pragma once
// Which part of a 3-D current reaches the vehicle: the surface layer, the depth average or
// the current at a depth, as weights of the model's layers in one water column.
#include <string>
#include <vector>

namespace tideplan {

struct CurrentLayer {
  enum class Kind { surface, depth_average, depth };
  Kind kind = Kind::surface;
  double depth_m = 0;  // below the surface, for Kind::depth
};

// Weights (summing to 1) of `layers` layers ordered from the surface down, whose thicknesses
// are `fractions` of the water column (summing to 1). A depth between two layer centres is
// interpolated linearly; above the first centre or below the last it takes that layer.
// `centres`: where each layer's value is given, as fractions of the column below the surface
// (ROMS's rho levels, which a stretched grid does not place midway between its w levels);
// nullptr: midway.
void layer_weights(const CurrentLayer& layer, const double* fractions, int layers,
                   double water_depth_m, double* weights, const double* centres = nullptr);

}  // namespace tideplan
