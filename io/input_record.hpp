#pragma once
// What a stage read, by content (docs/operations.md, "What a run does"): the SHA-256 of each
// input, taken before the stage reads it and confirmed afterwards by the file's identity
// (inode, size, modification and change times), so the checksum is that of what was read.
// Each stage keeps its record in the work folder as .stage-inputs/<stage>.sha256, in the
// format of sha256sum (`cd WORK && sha256sum -c .stage-inputs/tideplan-solve.sha256`); a
// stage is up to date when its outputs exist and its inputs hash to its record. File times
// decide nothing: `cp -p`, `rsync -t` and clocks lie.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace tideplan {

struct InputRecord {
  struct Entry {
    std::string path;    // relative to the work folder when inside it, else as given
    std::string sha256;
    std::filesystem::path file;  // as given, for reading
    // Identity when hashed: a file replaced or written meanwhile differs in one of these.
    unsigned long long device = 0, inode = 0, bytes = 0;
    long long mtime_ns = 0, ctime_ns = 0;
  };
  std::vector<Entry> entries;
};

// Hashes those of `inputs` that exist (in order, duplicates once): an input that appears
// later makes the stage stale.
InputRecord record_inputs(const std::vector<std::filesystem::path>& inputs, const std::filesystem::path& work_dir);

// std::runtime_error naming the file when an input was replaced or written since
// record_inputs: its checksum would not be that of what the stage read.
void confirm_unchanged(const InputRecord& record);

std::filesystem::path input_record_path(const std::filesystem::path& work_dir, const std::string& stage);
void write_input_record(const std::filesystem::path& work_dir, const std::string& stage, const InputRecord& record);

// Why the stage must run (an output missing, no record, an input added, gone or changed), or
// nullopt when it is up to date.
std::optional<std::string> why_stale(const std::filesystem::path& work_dir, const std::string& stage,
                                     const std::vector<std::filesystem::path>& inputs,
                                     const std::vector<std::filesystem::path>& outputs);

}  // namespace tideplan
