#include "io/input_record.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "io/atomic_output.hpp"
#include "io/file_checksum.hpp"

namespace fs = std::filesystem;

namespace tideplan {
namespace {

std::string shown_path(const fs::path& file, const fs::path& work_dir) {
  std::error_code ec;
  const fs::path abs = fs::absolute(file, ec).lexically_normal();
  const fs::path work = fs::absolute(work_dir, ec).lexically_normal();
  const fs::path rel = abs.lexically_relative(work);
  // Inside the work folder the path is relative: the run's staging folder changes its name
  // every run and starts as hard links of the last set, record included.
  if (!rel.empty() && *rel.begin() != "..") return rel.string();
  return file.string();
}

bool identity(const fs::path& file, InputRecord::Entry& e) {
  struct stat st{};
  if (stat(file.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return false;
  e.device = st.st_dev, e.inode = st.st_ino, e.bytes = static_cast<unsigned long long>(st.st_size);
  e.mtime_ns = st.st_mtim.tv_sec * 1000000000LL + st.st_mtim.tv_nsec;
  e.ctime_ns = st.st_ctim.tv_sec * 1000000000LL + st.st_ctim.tv_nsec;
  return true;
}

// sha256sum's line format: a path with a backslash is escaped and the line marked with one
// (control characters never reach here: paths holding them are refused).
std::string record_line(const InputRecord::Entry& e) {
  std::string path;
  for (const char c : e.path) path += c == '\\' ? std::string("\\\\") : std::string(1, c);
  return (path.size() != e.path.size() ? "\\" : "") + e.sha256 + "  " + path + "\n";
}

std::vector<std::pair<std::string, std::string>> read_record(const fs::path& file) {
  std::vector<std::pair<std::string, std::string>> out;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    const bool escaped = !line.empty() && line[0] == '\\';
    if (escaped) line.erase(0, 1);
    if (line.size() < 67 || line.compare(64, 2, "  ") != 0) return {};  // not a record: stale
    std::string path;
    for (std::size_t k = 66; k < line.size(); ++k) {
      if (escaped && line[k] == '\\' && k + 1 < line.size()) ++k;
      path += line[k];
    }
    out.emplace_back(path, line.substr(0, 64));
  }
  return out;
}

}  // namespace

InputRecord record_inputs(const std::vector<fs::path>& inputs, const fs::path& work_dir) {
  InputRecord r;
  for (const fs::path& file : inputs) {
    InputRecord::Entry e;
    e.file = file;
    e.path = shown_path(file, work_dir);
    if (std::any_of(r.entries.begin(), r.entries.end(), [&](const auto& o) { return o.path == e.path; })) continue;
    if (!identity(file, e)) continue;
    e.sha256 = sha256_file_hex(file);
    InputRecord::Entry after;
    // Written while it was hashed: the checksum is of no one version.
    if (!identity(file, after) || after.inode != e.inode || after.bytes != e.bytes || after.mtime_ns != e.mtime_ns ||
        after.ctime_ns != e.ctime_ns)
      throw std::runtime_error(file.string() + ": changed while its checksum was taken; run again");
    r.entries.push_back(e);
  }
  return r;
}

void confirm_unchanged(const InputRecord& record) {
  for (const auto& e : record.entries) {
    InputRecord::Entry now;
    if (!identity(e.file, now) || now.device != e.device || now.inode != e.inode || now.bytes != e.bytes ||
        now.mtime_ns != e.mtime_ns || now.ctime_ns != e.ctime_ns)
      throw std::runtime_error(e.file.string() +
                               ": replaced or written while the stage read it (its checksum would not be of what "
                               "was read); run again");
  }
}

fs::path input_record_path(const fs::path& work_dir, const std::string& stage) {
  return work_dir / ".stage-inputs" / (stage + ".sha256");
}

void write_input_record(const fs::path& work_dir, const std::string& stage, const InputRecord& record) {
  AtomicOutput out(input_record_path(work_dir, stage));
  {
    std::ofstream f(out.temporary());
    for (const auto& e : record.entries) f << record_line(e);
    f.flush();
    if (!f) throw std::runtime_error(out.temporary().string() + ": cannot be written");
  }
  out.commit();
}

std::optional<std::string> why_stale(const fs::path& work_dir, const std::string& stage,
                                     const std::vector<fs::path>& inputs, const std::vector<fs::path>& outputs) {
  for (const fs::path& o : outputs)
    if (!fs::exists(o)) return shown_path(o, work_dir) + " is missing";
  const fs::path record_file = input_record_path(work_dir, stage);
  if (!fs::exists(record_file)) return "no record of the inputs its outputs were made from";
  const auto recorded = read_record(record_file);
  const InputRecord now = record_inputs(inputs, work_dir);
  for (const auto& e : now.entries) {
    const auto it = std::find_if(recorded.begin(), recorded.end(), [&](const auto& r) { return r.first == e.path; });
    if (it == recorded.end()) return e.path + " is a new input";
    if (it->second != e.sha256) return e.path + " changed";
  }
  for (const auto& r : recorded)
    if (std::none_of(now.entries.begin(), now.entries.end(), [&](const auto& e) { return e.path == r.first; }))
      return r.first + " is no longer an input";
  return std::nullopt;
}

}  // namespace tideplan
