#pragma once
// The children of a process, from /proc: for tests that check that a stage leaves none behind
// (export's make_figures.py and its workers).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <sys/types.h>

namespace tideplan::test {

// `with_zombies`: also those that have ended and wait to be reaped.
inline std::vector<pid_t> children_of(pid_t parent, bool with_zombies = false) {
  std::vector<pid_t> out;
  for (const auto& e : std::filesystem::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(e.path() / "stat");
    std::string line;
    std::getline(stat, line);
    const auto close = line.rfind(')');
    if (close == std::string::npos) continue;
    char state = 0;
    int ppid = 0;
    if (std::sscanf(line.c_str() + close + 1, " %c %d", &state, &ppid) == 2 && ppid == parent &&
        (with_zombies || state != 'Z'))
      out.push_back(std::stoi(name));
  }
  return out;
}

}  // namespace tideplan::test
