#pragma once
// The benchmarks' timing: the least wall time of `runs` calls, since the machine is shared and
// only the quietest run says what the code costs.
#include <algorithm>
#include <chrono>

namespace tideplan::bench {

template <class Run>
double best_of(int runs, Run&& run) {
  double best = 1e300;
  for (int k = 0; k < runs; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    run();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

}  // namespace tideplan::bench
