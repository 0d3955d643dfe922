// make bench: ensemble members per second on the Sado grid (scenarios/sado-ensemble.yaml's
// members at 100 m, 12 h window, one speed), the ensemble stage alone under `mpirun -np 1` and
// `-np 2`, one OpenMP thread per rank (OMP_NUM_THREADS=1), on a prepared central run: each
// member is a perturbed forecast read, regridded and solved (docs/ensembles.md). Best of 2.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "tests/support/fixtures.hpp"

using namespace tideplan;
namespace fs = std::filesystem;

namespace {

constexpr int kMembers = 8;

int run(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

}  // namespace

int main() {
  const fs::path dir = test::temp_dir("bench-ensemble");
  // sado-ensemble with kMembers members, its data paths absolute.
  std::string text = test::shipped_scenario_text("sado-ensemble");
  text.replace(text.find("members: 16"), 11, "members: " + std::to_string(kMembers));
  const fs::path yaml = dir / "bench-ensemble.yaml", work = dir / "out";
  test::write_text(yaml, "name: bench-ensemble\nwork_dir: " + work.string() + "\n" + text +
                             "\nexport:\n  figures: false\n  report: false\n");
  // The central run (and one ensemble run, which also warms the file cache).
  if (run("BIN=" TIDEPLAN_BIN_DIR " " TIDEPLAN_SOURCE_DIR "/scripts/run-scenario " + yaml.string() +
          " > " + (dir / "prepare.log").string() + " 2>&1") != 0) {
    std::fprintf(stderr, "bench_ensemble: the central run failed (%s)\n", (dir / "prepare.log").c_str());
    return 1;
  }
  const fs::path staging = fs::canonical(work);
  std::printf("ensemble stage, %d Sado members (100 m, 12 h window, 1.0 m/s), OMP_NUM_THREADS=1 per rank\n", kMembers);
  double rate[3] = {0, 0, 0};
  for (int ranks : {1, 2}) {
    double best = 1e9;
    for (int rep = 0; rep < 2; ++rep) {
      const auto t0 = std::chrono::steady_clock::now();
      const std::string cmd = "OMP_NUM_THREADS=1 mpirun --oversubscribe --allow-run-as-root -np " +
                              std::to_string(ranks) + " -x OMP_NUM_THREADS " TIDEPLAN_BIN_DIR "/tideplan-ensemble --scenario " +
                              yaml.string() + " --work-dir " + staging.string() + " > " +
                              (dir / "ensemble.log").string() + " 2>&1";
      if (run(cmd) != 0) {
        std::fprintf(stderr, "bench_ensemble: %s failed\n", cmd.c_str());
        return 1;
      }
      best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    rate[ranks] = kMembers / best;
    std::printf("%d rank(s): %7.2f s for %d members, %6.3f members/s\n", ranks, best, kMembers, rate[ranks]);
  }
  std::printf("2 ranks / 1 rank: %.2f x (issue 14: >= 1.7 x)\n", rate[2] / rate[1]);
  std::printf("{\"bench\":\"ensemble-members\",\"members\":%d,\"members_per_s_1\":%.4f,\"members_per_s_2\":%.4f,"
              "\"speedup\":%.3f}\n",
              kMembers, rate[1], rate[2], rate[2] / rate[1]);
}
