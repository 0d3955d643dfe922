#pragma once
// SHA-256 checksums of input files, for the provenance of exported products (OpenSSL).
#include <cstdint>
#include <filesystem>
#include <string>

namespace tideplan {

// Lower-case hex digest of a byte string.
std::string sha256_hex(const std::string& bytes);
// Of a whole file, read in blocks; InputError naming the file when it cannot be read.
std::string sha256_file_hex(const std::filesystem::path& path);

}  // namespace tideplan
