#include "pipeline/stage/stage_main.hpp"

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <exception>
#include <utility>

#include "core/errors.hpp"
#include "io/gdal_errors.hpp"
#include "io/input_record.hpp"
#include "io/log.hpp"
#include "io/write_failure.hpp"
#include "pipeline/stage/stage_guard.hpp"
#include "tideplan/version.hpp"

namespace tideplan {
namespace {

// Every stage reads the scenario and the defaults besides its own inputs.
std::vector<std::filesystem::path> all_inputs(const Scenario& s, const StageFiles& io) {
  std::vector<std::filesystem::path> in{s.file, ScenarioFile::default_defaults_path()};
  in.insert(in.end(), io.inputs.begin(), io.inputs.end());
  return in;
}

// The stage's own executable counts as an input: a new build reruns it, a rebuild of the
// same code does not. Not confirmed after the run: the running image is the one hashed.
InputRecord::Entry executable_entry(const std::filesystem::path& work_dir) {
  const InputRecord r = record_inputs({std::filesystem::read_symlink("/proc/self/exe")}, work_dir);
  if (r.entries.empty()) throw std::runtime_error("/proc/self/exe: cannot be read");
  return r.entries.front();
}

}  // namespace

int run_stage(int argc, char** argv, const StageDefinition& stage) {
  start_stage_guard();  // before any thread exists (OpenMP, GDAL)
  Log::set_stage(stage.name.substr(stage.name.find('-') + 1));
  install_gdal_error_handler();
  CLI::App app{stage.summary, stage.name};
  app.set_version_flag("--version", std::string(stage.name) + " " + kVersion + " (commit " + kGitCommit + ")");
  std::string scenario_file, work_dir, forecast;
  bool verbose = false, print_io = false, up_to_date = false;
  app.add_option("--scenario", scenario_file, "scenario YAML file (merged over configs/defaults.yaml)")
      ->required();
  app.add_option("--work-dir", work_dir, "artefact folder (default: the scenario's work_dir, out/NAME)");
  app.add_option("--forecast", forecast, "model output file or glob (overrides forecast.path; also $FORECAST)");
  app.add_flag("--verbose", verbose, "debug log records");
  app.add_flag("--print-io", print_io, "print the stage's input and output files, one per line, and exit");
  app.add_flag("--up-to-date", up_to_date,
               "exit 0 when the outputs exist and the inputs are those they were made from (by checksum), "
               "else 3 saying why");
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
  std::filesystem::path work_folder;  // for the message when writing fails
  try {
    if (forecast.empty())
      if (const char* env = std::getenv("FORECAST")) forecast = env;
    for (const auto& [what, path] : {std::pair<const char*, const std::string&>{"--scenario", scenario_file},
                                     {"--work-dir", work_dir},
                                     {"--forecast (or $FORECAST)", forecast}})
      if (has_control_character(path))
        throw InputError(std::string(what) + ": expected a path without control characters (newline, tab), got " +
                         shown_value(path));
    // The default limit holds while the scenario is read: a parser may hang on a file too.
    set_stage_timeout(Scenario{}.stage_timeout_s, Scenario{}.stage_timeout_text);
    StageContext ctx{load_scenario(scenario_file)};
    set_stage_timeout(ctx.scenario.stage_timeout_s, ctx.scenario.stage_timeout_text);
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
    const Scenario& s = ctx.scenario;
    const StageFiles io = stage.files ? stage.files(s) : StageFiles{};
    if (up_to_date) {
      auto inputs = all_inputs(s, io);
      inputs.push_back(std::filesystem::read_symlink("/proc/self/exe"));
      if (const auto why = why_stale(s.work_dir, stage.name, inputs, io.outputs)) {
        std::printf("stale: %s\n", why->c_str());
        return kExitStale;
      }
      std::printf("up-to-date\n");
      return kExitOk;
    }
    work_folder = s.work_dir;
    // A read-only or unwritable work folder is refused now, not after the solve.
    if (!io.outputs.empty()) check_work_folder_writable(s.work_dir);
    // Hashed before they are read and confirmed after: the record is of what was read.
    InputRecord read = record_inputs(all_inputs(s, io), s.work_dir);
    stage.run(ctx);
    confirm_unchanged(read);
    if (!io.outputs.empty()) {
      read.entries.push_back(executable_entry(s.work_dir));
      write_input_record(s.work_dir, stage.name, read);
    }
    wait_if_stage_ending();
    return kExitOk;
  } catch (const InputError& e) {
    wait_if_stage_ending();
    Log::error(e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    wait_if_stage_ending();
    // The libraries name a full disk "HDF error" or "Permission denied": say what it is.
    const std::string why = work_folder.empty() ? "" : write_failure_reason(work_folder);
    Log::error(std::string("failed: ") + e.what() + (why.empty() ? "" : " - the work folder's file system: " + why));
    // A file whose writing failed stays open inside HDF5 (its close failed too), and HDF5's
    // exit handler then crashes closing it (SIGSEGV in H5F__close_cb, found with a full disk):
    // the stage ends without the libraries' exit handlers. Its own temporaries are gone with
    // the stack that held them.
    std::fflush(nullptr);
    std::cout.flush();
    std::cerr.flush();
    std::_Exit(kExitFailure);
  }
}

}  // namespace tideplan
