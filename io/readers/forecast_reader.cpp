#include "io/readers/forecast_reader.hpp"

#include "core/errors.hpp"
#include "io/readers/cf_generic_reader.hpp"
#include "io/readers/delft3d_reader.hpp"
#include "io/readers/model_layouts.hpp"
#include "io/readers/roms_reader.hpp"

namespace tideplan {
namespace {

// Every model layout: its name in forecast.layout and its reader (one file each,
// docs/architecture.md "Adding a reader").
struct ModelLayout {
  const char* name;
  std::unique_ptr<ForecastReader> (*open)(const std::filesystem::path&, const ForecastSpec&);
};
constexpr ModelLayout kLayouts[] = {
    {"cf", open_cf_generic},
    {"roms", open_roms},
    {"delft3d", open_delft3d},
};

}  // namespace

std::vector<std::string> model_layout_names() {
  std::vector<std::string> out;
  for (const ModelLayout& l : kLayouts) out.emplace_back(l.name);
  return out;
}

std::unique_ptr<ForecastReader> open_forecast_file(const std::filesystem::path& file, const ForecastSpec& spec) {
  for (const ModelLayout& l : kLayouts)
    if (spec.layout == l.name) return l.open(file, spec);
  std::string names;
  for (const ModelLayout& l : kLayouts) names += (names.empty() ? "" : ", ") + std::string(l.name);
  throw InputError("forecast.layout: '" + spec.layout + "' (expected one of " + names + ")");
}

}  // namespace tideplan
