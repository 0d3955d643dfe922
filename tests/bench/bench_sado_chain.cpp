// make bench: the Sado job's stages one after another as `make scenario=sado` runs them
// (synth-forecast, ingest, regrid, solve, derive, export with its figures), nothing cached, in
// a fresh folder; the wall time of each stage, the solver's own time per vehicle speed (from its
// log), and one JSON line with issue 17's goals beside them (chain <= 10 s, export <= 1.5 s,
// solve <= 0.2 s per speed). The QGIS checks and the HTML report of scripts/run-scenario are
// not part of the chain.
#include <chrono>
#include <cstdio>
#include <regex>
#include <string>
#include <vector>

#include "tests/support/fixtures.hpp"

using namespace tideplan::test;

int main() {
  const auto dir = temp_dir("bench-sado-chain");
  const auto scenario = dir / "sado.yaml";
  write_text(scenario, "work_dir: " + (dir / "out").string() + "\n" + shipped_scenario_text("sado"));
  const std::string common = "--scenario " + scenario.string() + " --work-dir " + (dir / "out").string();
  std::printf("the Sado job, stage by stage, nothing cached\n%-16s %8s\n", "stage", "wall_s");
  double chain = 0;
  std::string json;
  std::vector<double> solve_per_speed;
  for (const std::string stage : {"synth-forecast", "ingest", "regrid", "solve", "derive", "export"}) {
    const std::string extra =
        stage == "ingest" ? " --forecast " + (dir / "out" / "synthetic" / "sado-map.nc").string() : "";
    const auto t0 = std::chrono::steady_clock::now();
    const StageRun run = run_stage_exe("tideplan-" + stage, common + extra);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (run.status != 0) {
      std::fprintf(stderr, "bench_sado_chain: tideplan-%s failed (status %d):\n%s\n", stage.c_str(), run.status,
                   run.output.c_str());
      return 1;
    }
    std::printf("%-16s %8.2f\n", stage.c_str(), s);
    chain += s;
    if (stage == "solve") {  // the solver's own time per speed, as it logs it
      const std::regex done(R"(solve ([0-9.]+) m/s: done in ([0-9.]+) s)");
      for (auto m = std::sregex_iterator(run.output.begin(), run.output.end(), done); m != std::sregex_iterator(); ++m)
        solve_per_speed.push_back(std::stod((*m)[2]));
    }
    char field[64];
    std::snprintf(field, sizeof field, ",\"%s_s\":%.2f", stage.c_str(), s);
    json += field;
  }
  std::string speeds;
  for (const double s : solve_per_speed) {
    char one[32];
    std::snprintf(one, sizeof one, "%s%.2f", speeds.empty() ? "" : ",", s);
    speeds += one;
  }
  std::printf("%-16s %8.2f (goal 10 s); export goal 1.5 s; solve per speed [%s] s (goal 0.2 s)\n", "chain", chain,
              speeds.c_str());
  std::printf("{\"bench\":\"sado-chain\"%s,\"chain_s\":%.2f,\"solve_per_speed_s\":[%s],\"chain_goal_s\":10,"
              "\"export_goal_s\":1.5,\"solve_goal_s\":0.2}\n",
              json.c_str(), chain, speeds.c_str());
  return 0;
}
