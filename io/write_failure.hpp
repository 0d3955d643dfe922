#pragma once
// What the operator needs to hear when writing the products fails: the libraries say
// "NetCDF: HDF error" for a full disk and "Permission denied" for a read-only file system
// (issue 16). The file system holding the work folder says which it is.
#include <filesystem>
#include <string>

namespace tideplan {

// "no space left on device (12 KiB free on /data)" or "read-only file system (/data)" for the
// file system holding `path` (or its nearest existing parent); "" when it is neither.
std::string write_failure_reason(const std::filesystem::path& path);

// Refuses, before any work, a work folder the stage cannot create or write a file in:
// InputError "<folder>: cannot write the work folder: <reason>".
void check_work_folder_writable(const std::filesystem::path& folder);

}  // namespace tideplan
