#pragma once
// Pieces of QGIS style XML (the <renderer-v2>, <labeling> and <temporal> elements of a .qml
// or of a layer in a .qgs), written as text so that neither the build nor the run needs QGIS.
// Colours are "r,g,b,a" (0-255), sizes in millimetres unless a unit says otherwise.
#include <string>
#include <vector>

namespace tideplan::qgis {

std::string xml_escaped(const std::string& text);

struct Colour {
  int r = 0, g = 0, b = 0, a = 255;
  std::string text() const;  // "r,g,b,a"
};

// One symbol of a renderer (`name` is its index in the renderer's <symbols>).
std::string line_symbol(const std::string& name, Colour c, double width_mm, bool dashed, bool arrows);
std::string fill_symbol(const std::string& name, Colour fill, Colour outline, double outline_mm);
// A circle of `size` (its diameter) in millimetres, or in map units when `map_units`.
std::string marker_symbol(const std::string& name, const std::string& shape, Colour fill, Colour outline,
                          double size, bool map_units = false);
// A marker drawn on top of another (the target disc and its centre).
std::string stacked_marker_symbol(const std::string& name, const std::vector<std::string>& marker_layers);
std::string marker_layer(const std::string& shape, Colour fill, Colour outline, double size, bool map_units,
                         const std::string& fill_expression = "");

std::string single_symbol_renderer(const std::string& symbol);

struct Category {
  std::string value, label, symbol;  // symbol: made with the name of its index
};
// `attribute` is a field name or an expression.
std::string categorized_renderer(const std::string& attribute, const std::vector<Category>& categories);

// Labels from a field (or an expression), on lines (along them) or beside points.
std::string labeling(const std::string& field, bool is_expression, bool on_lines, Colour text, double size_pt);

// QGIS 3.22 reads a GeoPackage DateTime as local time whatever its time zone says (a UTC
// 02:00 becomes 02:00 Lisbon, 01:00 UTC): for each stored field F a virtual field F_utc, the
// same wall-clock time declared UTC, which the temporal controller and expressions use.
std::string utc_fields(const std::vector<std::string>& fields);

// The layer's features are instants at the DateTime field `field`; QGIS's temporal controller
// shows those up to the current frame's end (`accumulate`).
std::string temporal_instants(const std::string& field, bool accumulate);

}  // namespace tideplan::qgis
