#pragma once
// A QGIS layer style (.qml) beside a GeoTIFF, so that the map opens with a colour ramp suited
// to it instead of QGIS's grey stretch.
#include <filesystem>
#include <limits>
#include <string>

namespace tideplan {

enum class ColourRamp {
  sequential,  // viridis: times, durations
  diverging,   // blue-white-red around zero: velocity gain, arrival mismatch
  mask,        // two classes: 0 transparent, 1 highlighted (rendezvous bands)
};

struct RasterStyle {
  ColourRamp ramp = ColourRamp::sequential;
  double min = 0, max = 1;  // the data's range (diverging: symmetric about 0 is usual)
  std::string units;        // "s" (legend in min and h), "h" (with time_origin: clock times), "1"
  int band = 1;
  // Values in hours since this UTC time (time rasters): the legend shows UTC clock times.
  double time_origin = std::numeric_limits<double>::quiet_NaN();
  double band_s = 0;  // masks: the rendezvous band's half-width, for the legend
};

// The <pipe> element of the style: the same in the .qml and in tideplan.qgs's layer.
std::string raster_style_elements(const RasterStyle& style);

// Atomically. The style of `tif` is written as tif with the extension .qml.
void write_qgis_style(const std::filesystem::path& tif, const RasterStyle& style);

}  // namespace tideplan
