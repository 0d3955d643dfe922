#pragma once
// A loop over time steps run in parallel (OpenMP), for work whose steps are independent.
// An exception may not leave an OpenMP region, so the first InputError thrown by any step
// is carried out and rethrown once the loop is done; the other steps still run.
#include <cstddef>
#include <optional>

#include "core/errors.hpp"

namespace tideplan {

template <class Step>
void parallel_times(std::size_t count, const Step& step) {
  std::optional<InputError> error;
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < count; ++k) {
    try {
      step(k);
    } catch (const InputError& e) {
#pragma omp critical(parallel_times_error)
      if (!error) error = e;
    }
  }
  if (error) throw *error;
}

}  // namespace tideplan
