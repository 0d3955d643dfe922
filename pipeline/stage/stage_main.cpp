#include "pipeline/stage/stage_main.hpp"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <utility>

#include "core/errors.hpp"
#include "io/log.hpp"
#include "tideplan/version.hpp"

namespace tideplan {

int run_stage(int argc, char** argv, const StageDefinition& stage) {
  Log::set_stage(stage.name.substr(stage.name.find('-') + 1));
  CLI::App app{stage.summary, stage.name};
  app.set_version_flag("--version", std::string(stage.name) + " " + kVersion + " (commit " + kGitCommit + ")");
  std::string scenario_file, work_dir, forecast;
  bool verbose = false, print_io = false;
  app.add_option("--scenario", scenario_file, "scenario YAML file (merged over configs/defaults.yaml)")
      ->required();
  app.add_option("--work-dir", work_dir, "artefact folder (default: the scenario's work_dir, out/NAME)");
  app.add_option("--forecast", forecast, "model output file or glob (overrides forecast.path; also $FORECAST)");
  app.add_flag("--verbose", verbose, "debug log records");
  app.add_flag("--print-io", print_io, "print the stage's input and output files, one per line, and exit");
  if (stage.add_options) stage.add_options(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    Log::error(e.what() + std::string(" (see --help)"));
    return kExitBadInput;
  }
  if (verbose) Log::set_level(LogLevel::debug);
  try {
    if (forecast.empty())
      if (const char* env = std::getenv("FORECAST")) forecast = env;
    for (const auto& [what, path] : {std::pair<const char*, const std::string&>{"--scenario", scenario_file},
                                     {"--work-dir", work_dir},
                                     {"--forecast (or $FORECAST)", forecast}})
      if (has_control_character(path))
        throw InputError(std::string(what) + ": expected a path without control characters (newline, tab), got " +
                         shown_value(path));
    StageContext ctx{load_scenario(scenario_file)};
    if (!work_dir.empty()) {
      // The generated synthetic forecast lives in the work folder, so it moves with it
      // (scripts/run-scenario runs every stage in a staging folder).
      Scenario& s = ctx.scenario;
      if (s.forecast.synthetic.enabled && s.forecast.path == (s.work_dir / kSyntheticForecastFile).string())
        s.forecast.path = (std::filesystem::path(work_dir) / kSyntheticForecastFile).string();
      s.work_dir = work_dir;
    }
    if (!forecast.empty()) ctx.scenario.forecast.path = forecast;
    if (print_io) {
      const StageFiles io = stage.files ? stage.files(ctx.scenario) : StageFiles{};
      // "work" tells scripts/run-scenario which folder to lock and stage (docs/operations.md).
      std::printf("work %s\n", ctx.scenario.work_dir.c_str());
      std::printf("in %s\nin %s\n", ctx.scenario.file.c_str(), ScenarioFile::default_defaults_path().c_str());
      for (const auto& f : io.inputs) std::printf("in %s\n", f.c_str());
      for (const auto& f : io.outputs) std::printf("out %s\n", f.c_str());
      return kExitOk;
    }
    stage.run(ctx);
    return kExitOk;
  } catch (const InputError& e) {
    Log::error(e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    Log::error(std::string("failed: ") + e.what());
    return kExitFailure;
  }
}

}  // namespace tideplan
