#include "io/exports/qgis_symbols.hpp"

#include <cstdio>

namespace tideplan::qgis {
namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string prop(const std::string& k, const std::string& v) {
  return "<prop k=\"" + k + "\" v=\"" + xml_escaped(v) + "\"/>";
}

// QGIS's data-defined property: the fill colour from an expression.
std::string fill_colour_from(const std::string& expression) {
  if (expression.empty()) return "";
  return "<data_defined_properties><Option type=\"Map\"><Option type=\"QString\" name=\"name\" value=\"\"/>"
         "<Option type=\"Map\" name=\"properties\"><Option type=\"Map\" name=\"fillColor\">"
         "<Option type=\"bool\" name=\"active\" value=\"true\"/>"
         "<Option type=\"QString\" name=\"expression\" value=\"" +
         xml_escaped(expression) +
         "\"/><Option type=\"int\" name=\"type\" value=\"3\"/></Option></Option>"
         "<Option type=\"QString\" name=\"type\" value=\"collection\"/></Option></data_defined_properties>";
}

std::string symbol(const char* type, const std::string& name, const std::string& layers) {
  return "<symbol type=\"" + std::string(type) + "\" name=\"" + name +
         "\" alpha=\"1\" clip_to_extent=\"1\" force_rhr=\"0\">" + layers + "</symbol>";
}

}  // namespace

std::string xml_escaped(const std::string& text) {
  std::string out;
  for (char c : text) switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  return out;
}

std::string Colour::text() const {
  return std::to_string(r) + "," + std::to_string(g) + "," + std::to_string(b) + "," + std::to_string(a);
}

std::string marker_layer(const std::string& shape, Colour fill, Colour outline, double size, bool map_units,
                         const std::string& fill_expression) {
  const std::string unit = map_units ? "MapUnit" : "MM";
  return "<layer class=\"SimpleMarker\" enabled=\"1\" locked=\"0\" pass=\"0\">" + prop("name", shape) +
         prop("color", fill.text()) + prop("outline_color", outline.text()) + prop("outline_style", "solid") +
         prop("outline_width", "0.4") + prop("outline_width_unit", "MM") + prop("size", number(size)) +
         prop("size_unit", unit) + prop("scale_method", "diameter") + prop("angle", "0") +
         fill_colour_from(fill_expression) + "</layer>";
}

std::string line_symbol(const std::string& name, Colour c, double width_mm, bool dashed, bool arrows) {
  std::string layers = "<layer class=\"SimpleLine\" enabled=\"1\" locked=\"0\" pass=\"0\">" +
                       prop("line_color", c.text()) + prop("line_width", number(width_mm)) +
                       prop("line_width_unit", "MM") + prop("line_style", dashed ? "dash" : "solid") +
                       prop("capstyle", "round") + prop("joinstyle", "round") + "</layer>";
  // Arrowheads along the line say which way the vehicle goes.
  if (arrows)
    layers += "<layer class=\"MarkerLine\" enabled=\"1\" locked=\"0\" pass=\"0\">" + prop("placement", "interval") +
              prop("interval", "15") + prop("interval_unit", "MM") + prop("offset_along_line", "7") +
              prop("offset_along_line_unit", "MM") + prop("rotate", "1") +
              symbol("marker", "@" + name + "@1", marker_layer("filled_arrowhead", c, c, 3.2, false)) + "</layer>";
  return symbol("line", name, layers);
}

std::string fill_symbol(const std::string& name, Colour fill, Colour outline, double outline_mm) {
  return symbol("fill", name,
                "<layer class=\"SimpleFill\" enabled=\"1\" locked=\"0\" pass=\"0\">" + prop("color", fill.text()) +
                    prop("style", "solid") + prop("outline_color", outline.text()) +
                    prop("outline_style", outline.a ? "solid" : "no") + prop("outline_width", number(outline_mm)) +
                    prop("outline_width_unit", "MM") + prop("joinstyle", "round") + "</layer>");
}

std::string marker_symbol(const std::string& name, const std::string& shape, Colour fill, Colour outline,
                          double size, bool map_units) {
  return symbol("marker", name, marker_layer(shape, fill, outline, size, map_units));
}

std::string stacked_marker_symbol(const std::string& name, const std::vector<std::string>& marker_layers) {
  std::string layers;
  for (const auto& l : marker_layers) layers += l;
  return symbol("marker", name, layers);
}

std::string single_symbol_renderer(const std::string& sym) {
  return "<renderer-v2 type=\"singleSymbol\" symbollevels=\"0\" forceraster=\"0\" enableorderby=\"0\"><symbols>" +
         sym + "</symbols><rotation/><sizescale/></renderer-v2>";
}

std::string categorized_renderer(const std::string& attribute, const std::vector<Category>& categories) {
  std::string cats, syms;
  for (std::size_t k = 0; k < categories.size(); ++k) {
    cats += "<category render=\"true\" symbol=\"" + std::to_string(k) + "\" value=\"" +
            xml_escaped(categories[k].value) + "\" label=\"" + xml_escaped(categories[k].label) + "\"/>";
    syms += categories[k].symbol;
  }
  return "<renderer-v2 type=\"categorizedSymbol\" attr=\"" + xml_escaped(attribute) +
         "\" symbollevels=\"0\" forceraster=\"0\" enableorderby=\"0\"><categories>" + cats + "</categories><symbols>" +
         syms + "</symbols><rotation/><sizescale/></renderer-v2>";
}

std::string labeling(const std::string& field, bool is_expression, bool on_lines, Colour text, double size_pt) {
  // QgsPalLayerSettings: placement 2 = along lines, 1 = around points (6 = cartographic);
  // placementFlags 4 = on the line itself.
  const std::string placement = on_lines ? "placement=\"2\" placementFlags=\"4\" repeatDistance=\"60\" "
                                           "repeatDistanceUnits=\"MM\" overrunDistance=\"0\""
                                         : "placement=\"6\" placementFlags=\"10\" dist=\"1\" distUnits=\"MM\"";
  return "<labeling type=\"simple\"><settings calloutType=\"simple\"><text-style fieldName=\"" + xml_escaped(field) +
         "\" isExpression=\"" + (is_expression ? "1" : "0") + "\" fontSize=\"" + number(size_pt) +
         "\" fontSizeUnit=\"Point\" textColor=\"" + text.text() +
         "\" textOpacity=\"1\" fontWeight=\"50\" fontItalic=\"0\" multilineHeight=\"1\">"
         "<text-buffer bufferDraw=\"1\" bufferSize=\"0.8\" bufferSizeUnits=\"MM\" bufferColor=\"255,255,255,255\" "
         "bufferOpacity=\"0.9\" bufferJoinStyle=\"128\"/></text-style><placement " +
         placement + "/><rendering obstacle=\"1\" scaleVisibility=\"0\" drawLabels=\"1\" upsidedownLabels=\"0\"/>"
         "</settings></labeling>";
}

std::string utc_fields(const std::vector<std::string>& fields) {
  std::string out = "<expressionfields>";
  for (const auto& f : fields)
    out += "<field name=\"" + xml_escaped(f) + "_utc\" expression=\"" +
           xml_escaped("to_datetime(format_date(\"" + f + "\", 'yyyy-MM-dd''T''HH:mm:ss.zzz') || 'Z')") +
           "\" type=\"16\" typeName=\"datetime\" length=\"0\" precision=\"0\" subType=\"0\" comment=\"UTC\"/>";
  return out + "</expressionfields>";
}

std::string temporal_instants(const std::string& field, bool accumulate) {
  return "<temporal enabled=\"1\" mode=\"1\" startField=\"" + xml_escaped(field) +
         "\" endField=\"\" startExpression=\"\" endExpression=\"\" durationField=\"\" durationUnit=\"min\" "
         "fixedDuration=\"0\" accumulate=\"" + (accumulate ? "1" : "0") +
         "\"><fixedRange><start></start><end></end></fixedRange></temporal>";
}

}  // namespace tideplan::qgis
