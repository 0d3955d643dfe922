#pragma once
// For the tests of hostile input (docs/operations.md, "Threat model"): the tiny scenario in a
// work folder of any name, runs of scripts/run-scenario from a chosen current folder, and a
// snapshot of every file under a folder, to show that nothing outside the work folder changed.
#include <catch2/catch.hpp>

#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "tests/support/background_run.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/tiny_scenario.hpp"

namespace tideplan::test {

inline const std::string kRunScenarioScript = std::string(TIDEPLAN_SOURCE_DIR) + "/scripts/run-scenario";

// A YAML double-quoted scalar holding `text` exactly.
inline std::string yaml_quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\', out += c;
    else if (c == '\n') out += "\\n";
    else out += c;
  }
  return out + "\"";
}

// The tiny scenario (flow.nc written) with its work folder at `work` and its YAML at `yaml`.
inline TinyScenario tiny_scenario_at(const std::string& test_name, const std::filesystem::path& work,
                                     const std::filesystem::path& yaml, const std::string& extra = "",
                                     const std::string& window = "1h", int refine = 1) {
  TinyScenario s = make_tiny_scenario(test_name, extra, window, refine);
  std::string text = read_text(s.yaml);
  const std::string head = "name: tiny\nwork_dir: " + s.work.string() + "\n";
  REQUIRE(text.compare(0, head.size(), head) == 0);
  text = "name: tiny\nwork_dir: " + yaml_quoted(work.string()) + "\n" + text.substr(head.size());
  std::filesystem::remove_all(s.folder / "out");
  std::filesystem::remove(s.yaml);
  s.work = work;
  s.yaml = yaml;
  write_text(yaml, text);
  if (work.string().find('\n') == std::string::npos) write_tiny_flow(s, work / "flow.nc");
  return s;
}

struct ProgramRun {
  int status = -1;
  std::string output;
};

// Runs argv (argv[0] an absolute path) with `dir` as the current folder.
inline ProgramRun run_in(const std::filesystem::path& dir, std::vector<std::string> argv) {
  argv.insert(argv.begin(), {"/usr/bin/env", "-C", dir.string()});
  BackgroundRun run(argv);
  ProgramRun r;
  r.status = run.wait_exit();
  r.output = run.output();
  return r;
}

// scripts/run-scenario --from solve on the scenario file, the stages from this build.
inline ProgramRun run_scenario_in(const std::filesystem::path& dir, const std::filesystem::path& yaml) {
  return run_in(dir, {"BIN=" TIDEPLAN_BIN_DIR, kRunScenarioScript, "--from", "solve", yaml.string()});
}

// Every entry under `root` but those under `skip`: its kind, size, time and, for a file, bytes.
inline std::map<std::string, std::string> snapshot(const std::filesystem::path& root,
                                                   const std::set<std::filesystem::path>& skip = {}) {
  namespace fs = std::filesystem;
  std::map<std::string, std::string> out;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator(); ++it) {
    const fs::path& p = it->path();
    if (skip.count(p)) {
      if (it->is_directory() && !it->is_symlink()) it.disable_recursion_pending();
      continue;
    }
    const auto st = it->symlink_status();
    std::string rec = std::to_string(static_cast<int>(st.type()));
    if (fs::is_symlink(st)) {
      rec.append(" -> ").append(fs::read_symlink(p).string());
    } else if (fs::is_regular_file(st)) {
      rec.append(" ").append(std::to_string(fs::file_size(p)));
      rec.append(" ").append(std::to_string(fs::last_write_time(p).time_since_epoch().count()));
      rec.append(" ").append(read_text(p));
    }
    out[p.string()] = rec;
  }
  return out;
}

// The entries under `root` (recursively) whose file name starts with `prefix`.
inline std::vector<std::string> files_named(const std::filesystem::path& root, const std::string& prefix) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(root))
    if (e.path().filename().string().rfind(prefix, 0) == 0) out.push_back(e.path().string());
  return out;
}

}  // namespace tideplan::test
