#pragma once
// forecast.path as files: a single file or a glob of daily forecast files.
#include <filesystem>
#include <string>
#include <vector>

namespace tideplan {

// Matching files in name order; InputError naming the pattern when none exists.
std::vector<std::filesystem::path> expand_forecast_path(const std::string& pattern);

}  // namespace tideplan
