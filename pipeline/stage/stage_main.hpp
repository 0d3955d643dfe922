#pragma once
// What every stage executable shares: --scenario/--help/--version, loading and validating
// the scenario, log records, and exit statuses (0 success, 2 bad usage, configuration or
// input, 1 other failures, 75 when another run holds the scenario's lock), and the record of
// the inputs a stage read (io/input_record.hpp) that decides whether it must run again.
#include <CLI/CLI.hpp>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "io/scenario/scenario.hpp"

namespace tideplan {

inline constexpr int kExitOk = 0, kExitFailure = 1, kExitBadInput = 2, kExitLocked = 75;
// --up-to-date: the stage must run (its outputs are missing or were made from other inputs).
inline constexpr int kExitStale = 3;

struct StageContext {
  Scenario scenario;
};

struct StageFiles {
  std::vector<std::filesystem::path> inputs, outputs;  // no outputs: the stage has nothing to do
};

struct StageDefinition {
  std::string name;     // "tideplan-solve"
  std::string summary;  // one line for --help
  std::function<void(CLI::App&)> add_options;  // stage-specific flags (optional)
  std::function<void(const StageContext&)> run;
  // What the stage reads and writes, for scripts/run-scenario's "is it stale?" check
  // (--print-io). The scenario and defaults files are inputs of every stage.
  std::function<StageFiles(const Scenario&)> files;
};

int run_stage(int argc, char** argv, const StageDefinition& stage);

}  // namespace tideplan
