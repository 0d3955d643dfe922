#include "io/forecast_reader.hpp"

#include "core/errors.hpp"
#include "io/cf_generic_reader.hpp"
#include "io/delft3d_reader.hpp"
#include "io/roms_reader.hpp"

namespace tideplan {

std::unique_ptr<ForecastReader> open_forecast_file(const std::filesystem::path& file, const ForecastSpec& spec) {
  if (spec.layout == "delft3d") return open_delft3d(file, spec);
  if (spec.layout == "roms") return open_roms(file, spec);
  if (spec.layout == "cf") return open_cf_generic(file, spec);
  throw InputError("forecast.layout: '" + spec.layout + "' (expected cf, roms or delft3d)");
}

}  // namespace tideplan
