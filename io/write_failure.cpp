#include "io/write_failure.hpp"

#include <fcntl.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "core/errors.hpp"

namespace fs = std::filesystem;

namespace tideplan {
namespace {

fs::path nearest_existing(fs::path p) {
  std::error_code ec;
  while (!p.empty() && !fs::exists(p, ec)) {
    if (p == p.parent_path()) break;
    p = p.parent_path();
  }
  return p.empty() ? fs::path(".") : p;
}

// Below this much room a failed write is a full disk: HDF5 and GDAL need more than that for
// the metadata they write at the end.
constexpr double kFullBytes = 1024.0 * 1024.0;

}  // namespace

std::string write_failure_reason(const fs::path& path) {
  const fs::path at = nearest_existing(path);
  struct statvfs st;
  if (statvfs(at.c_str(), &st) != 0) return "";
  if (st.f_flag & ST_RDONLY) return "read-only file system (" + at.string() + ")";
  // root may write into the blocks reserved for it, so its room is f_bfree.
  const double room = double(geteuid() == 0 ? st.f_bfree : st.f_bavail) * double(st.f_frsize);
  if (room < kFullBytes) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.0f KiB", room / 1024.0);
    return "no space left on device (" + std::string(buf) + " free on " + at.string() + ")";
  }
  return "";
}

void check_work_folder_writable(const fs::path& folder) {
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) {
    const std::string why = write_failure_reason(folder);
    throw InputError(folder.string() + ": cannot create the work folder: " + (why.empty() ? ec.message() : why));
  }
  // Host and PID: the ranks of an MPI stage on several nodes probe one shared folder.
  char host[256] = "";
  gethostname(host, sizeof host - 1);
  const fs::path probe = folder / (".tmp-" + std::string(host) + "-" + std::to_string(getpid()) + "-write-probe");
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  const int err = errno;
  if (fd < 0) {
    const std::string why = write_failure_reason(folder);
    throw InputError(folder.string() + ": cannot write the work folder: " + (why.empty() ? std::strerror(err) : why));
  }
  ::close(fd);
  ::unlink(probe.c_str());
}

}  // namespace tideplan
