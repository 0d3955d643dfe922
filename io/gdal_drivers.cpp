#include "io/gdal_drivers.hpp"

#include <gdal.h>

#include <mutex>

namespace tideplan {

void register_gdal_drivers() {
  static std::once_flag registered;
  std::call_once(registered, [] { GDALAllRegister(); });
}

}  // namespace tideplan
