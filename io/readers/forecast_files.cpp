#include "io/readers/forecast_files.hpp"

#include <glob.h>

#include <algorithm>

#include "core/errors.hpp"

namespace tideplan {

std::vector<std::filesystem::path> expand_forecast_path(const std::string& pattern) {
  if (pattern.empty())
    throw InputError("forecast.path: empty (expected a model output file or a glob such as 'model/*.nc')");
  glob_t g{};
  const int st = glob(pattern.c_str(), 0, nullptr, &g);
  std::vector<std::filesystem::path> out;
  if (st == 0)
    for (std::size_t k = 0; k < g.gl_pathc; ++k) out.emplace_back(g.gl_pathv[k]);
  globfree(&g);
  if (out.empty())
    throw InputError("forecast.path: no file matches '" + pattern + "' (expected a model output file or a glob)");
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace tideplan
