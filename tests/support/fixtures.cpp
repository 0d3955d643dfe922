#include "tests/support/fixtures.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace tideplan::test {

namespace {

// "name-1234" left by a process that has ended: the previous run of this test. Its files are
// kept until then so that a failure can be looked at, but no longer, or every run of the
// suite would leave its hundreds of MB behind.
bool left_by_an_ended_run(const fs::path& dir, const std::string& name) {
  const std::string leaf = dir.filename().string();
  if (leaf.size() <= name.size() + 1 || leaf.compare(0, name.size() + 1, name + "-") != 0) return false;
  const std::string pid = leaf.substr(name.size() + 1);
  if (pid.find_first_not_of("0123456789") != std::string::npos) return false;
  return kill(static_cast<pid_t>(std::stol(pid)), 0) != 0 && errno == ESRCH;
}

}  // namespace

fs::path temp_dir(const std::string& name) {
  const fs::path root = fs::path(TIDEPLAN_BIN_DIR).parent_path() / "test-work";
  const fs::path p = root / (name + "-" + std::to_string(getpid()));
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(root, ec))
    if (entry.path() != p && left_by_an_ended_run(entry.path(), name)) fs::remove_all(entry.path(), ec);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

void write_text(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream out(path);
  out << text;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

StageRun run_stage_exe(const std::string& stage, const std::string& args) {
  const std::string cmd = std::string(TIDEPLAN_BIN_DIR) + "/" + stage + " " + args + " 2>&1";
  StageRun r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot run " + cmd);
  std::array<char, 4096> buf;
  std::size_t got;
  while ((got = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), got);
  const int st = pclose(pipe);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

}  // namespace tideplan::test
