#pragma once
// The model layouts tideplan reads (forecast.layout), from the one table in
// io/readers/forecast_reader.cpp: the scenario's validation and the reader factory both use it.
#include <string>
#include <vector>

namespace tideplan {

std::vector<std::string> model_layout_names();  // "cf", "roms", "delft3d"

}  // namespace tideplan
