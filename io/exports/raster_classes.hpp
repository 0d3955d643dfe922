#pragma once
// The legend classes of a raster's QGIS style: discrete classes with round bounds in the
// product's own units, so an analyst reads "1 h 30 – 2 h", "01:00–01:30 UTC" or "+25 to +50 %"
// instead of a continuous ramp labelled "17,201.6 / 0".
#include <string>
#include <vector>

#include "io/exports/qgis_style.hpp"

namespace tideplan {

struct RasterClass {
  double upper;        // values <= upper (and above the previous class's) take this class
  std::string label;
  std::string colour;  // #rrggbb
  int alpha = 255;
};

// Durations in s: steps of 1 min to 6 h, at most 10 classes. Times in hours since
// style.time_origin: classes on round UTC clock times. Gains (units "1", diverging): the range
// clipped to the physical -100 %, classes in % about 0. Masks: outside / inside the band.
std::vector<RasterClass> raster_classes(const RasterStyle& style);

// "45 min", "2 h", "1 h 30"
std::string duration_text(double seconds);

}  // namespace tideplan
