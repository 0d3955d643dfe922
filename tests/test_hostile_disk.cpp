// A full disk and a read-only output folder (issue 16, item 8): the libraries say "NetCDF: HDF
// error" and "Permission denied"; the stages and the runner say what it is, in one line, and
// leave no partial product. The file systems are real: a small tmpfs mounted for the test
// (root with the right to mount, as CI runs; elsewhere the tests say they were skipped).
#include <catch2/catch.hpp>

#include <sys/statvfs.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "tests/support/hostile_paths.hpp"

namespace fs = std::filesystem;
using namespace tideplan;
using namespace tideplan::test;

namespace {

const std::string kQuiet = "export:\n  figures: false\n  report: false\n";

// A tmpfs of `size` mounted on `dir` for the scope.
class TmpfsMount {
 public:
  TmpfsMount(fs::path dir, const std::string& size) : dir_(std::move(dir)) {
    fs::create_directories(dir_);
    mounted_ = std::system(("mount -t tmpfs -o size=" + size + " tmpfs '" + dir_.string() + "'").c_str()) == 0;
  }
  ~TmpfsMount() {
    if (mounted_) std::system(("umount -l '" + dir_.string() + "'").c_str());
  }
  bool mounted() const { return mounted_; }
  bool read_only() { return std::system(("mount -o remount,ro '" + dir_.string() + "'").c_str()) == 0; }

 private:
  fs::path dir_;
  bool mounted_ = false;
};

// Fills the file system of `dir` but `leave` bytes.
void fill(const fs::path& dir, double leave) {
  struct statvfs st;
  REQUIRE(statvfs(dir.c_str(), &st) == 0);
  const double room = double(st.f_bfree) * double(st.f_frsize) - leave;
  std::ofstream out(dir / "filler", std::ios::binary);
  const std::string block(4096, '\0');
  for (double written = 0; written + block.size() <= room; written += block.size()) out.write(block.data(), block.size());
}

std::size_t error_lines(const std::string& output) {
  std::size_t n = 0;
  for (std::size_t at = output.find("ERROR"); at != std::string::npos; at = output.find("ERROR", at + 1)) ++n;
  return n;
}

bool root() {
  if (geteuid() == 0) return true;
  WARN("not root: no tmpfs can be mounted, the test is skipped");
  return false;
}

// Root in a container without CAP_SYS_ADMIN cannot mount either: said, and skipped there. On
// the project's machines (and in CI) the mount works and the test runs.
bool mounted(const TmpfsMount& disk) {
  if (disk.mounted()) return true;
  WARN("mount -t tmpfs failed (no CAP_SYS_ADMIN here?): the test is skipped");
  return false;
}

}  // namespace

TEST_CASE("a full disk is reported as such when the value function is written, and no partial file stays") {
  if (!root()) return;
  const fs::path dir = temp_dir("hostile-disk-full");
  TmpfsMount disk(dir / "disk", "2m");
  if (!mounted(disk)) return;
  const fs::path work = dir / "disk" / "out" / "tiny";
  const TinyScenario s = tiny_scenario_at("hostile-disk-full-model", work, dir / "tiny.yaml", kQuiet);
  fill(dir / "disk", 8192);
  const StageRun r = run_stage_exe("tideplan-solve", "--scenario " + s.yaml.string());
  INFO(r.output);
  CHECK(r.status == 1);
  CHECK(r.output.find("no space left on device") != std::string::npos);
  CHECK(r.output.find(work.parent_path().parent_path().string()) != std::string::npos);
  CHECK(error_lines(r.output) == 1);
  CHECK_FALSE(fs::exists(work / "value.nc"));
  CHECK(files_named(dir / "disk", ".tmp-").empty());
}

TEST_CASE("a read-only work folder is refused before the solve, in one line, with exit 2") {
  if (!root()) return;
  const fs::path dir = temp_dir("hostile-disk-ro");
  TmpfsMount disk(dir / "disk", "4m");
  if (!mounted(disk)) return;
  const fs::path work = dir / "disk" / "out" / "tiny";
  // A solve of some seconds: the refusal must come before it.
  const TinyScenario s = tiny_scenario_at("hostile-disk-ro-model", work, dir / "tiny.yaml", kQuiet, "1h", 4);
  REQUIRE(disk.read_only());
  const auto t0 = std::chrono::steady_clock::now();
  const StageRun r = run_stage_exe("tideplan-solve", "--scenario " + s.yaml.string());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  INFO(r.output);
  CHECK(r.status == 2);
  CHECK(r.output.find(work.string() + ": cannot write the work folder: read-only file system") != std::string::npos);
  CHECK(error_lines(r.output) == 1);
  CHECK(r.output.find("solve 1.00 m/s") == std::string::npos);  // refused before solving
  CHECK_FALSE(fs::exists(work / "value.nc"));
  INFO("refused after " << seconds << " s");
}

TEST_CASE("the runner says in one line that the output folder is read-only, and exits 2") {
  if (!root()) return;
  const fs::path dir = temp_dir("hostile-disk-ro-run");
  TmpfsMount disk(dir / "disk", "4m");
  if (!mounted(disk)) return;
  const fs::path work = dir / "disk" / "out" / "tiny";
  const TinyScenario s = tiny_scenario_at("hostile-disk-ro-run-model", work, dir / "tiny.yaml", kQuiet);
  REQUIRE(disk.read_only());
  const ProgramRun r = run_scenario_in(dir, s.yaml);
  INFO(r.output);
  CHECK(r.status == 2);
  CHECK(r.output.find("run-scenario: cannot write beside the output folder " + work.string()) != std::string::npos);
  CHECK(r.output.find("Read-only file system") != std::string::npos);
  CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);
}
