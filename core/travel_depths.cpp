#include "core/travel_depths.hpp"

#include "core/errors.hpp"

namespace tideplan {

void TravelDepths::check(const std::string& what) const {
  if (depths_m.empty()) throw InputError(what + ": at least one travel depth is needed");
  for (std::size_t k = 0; k < depths_m.size(); ++k) {
    if (!(depths_m[k] >= 0) || !std::isfinite(depths_m[k]))
      throw InputError(what + ": depth " + std::to_string(depths_m[k]) + " m must be a finite depth >= 0 below the surface");
    if (k > 0 && !(depths_m[k] > depths_m[k - 1])) throw InputError(what + ": depths must be strictly ascending");
  }
  if (!(vertical_speed_mps > 0)) throw InputError(what + ": the vertical speed must be positive (m/s)");
}

}  // namespace tideplan
