#pragma once
// A map product as a described layer: one field on the solver's grid with what io needs to
// store it (a maps.nc variable with its CF attributes) and to show it (a GeoTIFF with a QGIS
// style), so that a new map product is one planner file and its description, with no edit to
// a writer (docs/architecture.md, "Adding a product").
#include <string>
#include <utility>
#include <vector>

namespace tideplan {

enum class LayerValues {
  utc_time,  // UTC seconds: a double in maps.nc; hours since the window start in its GeoTIFF
  quantity,  // a physical quantity in `units`: a float
};

enum class LayerRamp {
  sequential,  // times, durations, lengths
  diverging,   // about zero: gains, mismatches
};

struct MapLayer {
  std::string name;       // the maps.nc variable; its GeoTIFF is <name>.tif
  std::string long_name;  // CF long_name
  std::string units;      // CF units of a quantity ("s", "m", "1"); ignored for times
  LayerValues kind = LayerValues::quantity;
  std::string raster_title;  // the GeoTIFF band's description; empty: not exported as a GeoTIFF
  LayerRamp ramp = LayerRamp::sequential;
  std::vector<double> values;  // [y][x]; NaN where missing
};

// A layer from values of any arithmetic type ([y][x], NaN where missing).
template <class T>
MapLayer make_layer(std::string name, std::string long_name, std::string units, LayerValues kind,
                    std::string raster_title, LayerRamp ramp, const std::vector<T>& values) {
  return {std::move(name), std::move(long_name), std::move(units), kind, std::move(raster_title), ramp,
          std::vector<double>(values.begin(), values.end())};
}

// The layer called `name`; nullptr when there is none.
inline const MapLayer* find_layer(const std::vector<MapLayer>& layers, const std::string& name) {
  for (const MapLayer& l : layers)
    if (l.name == name) return &l;
  return nullptr;
}

}  // namespace tideplan
