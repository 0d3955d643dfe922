#include "io/exports/qgis_style.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

#include "io/atomic_output.hpp"
#include "io/exports/qgis_symbols.hpp"
#include "io/exports/raster_classes.hpp"

namespace tideplan {
namespace {

std::string number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

std::string raster_style_elements(const RasterStyle& s) {
  const std::vector<RasterClass> classes = raster_classes(s);
  const bool mask = s.ramp == ColourRamp::mask;
  const double lo = mask ? 0 : std::min(s.min, classes.front().upper);
  const double hi = classes.back().upper;
  std::ostringstream out;
  // DISCRETE: a value takes the first class whose upper bound it does not exceed; the legend
  // lists the classes with their labels.
  out << "  <pipe>\n"
      << "    <rasterrenderer type=\"singlebandpseudocolor\" band=\"" << s.band << "\" opacity=\"" << (mask ? "0.6" : "1")
      << "\" alphaBand=\"-1\" classificationMin=\"" << number(lo) << "\" classificationMax=\"" << number(hi)
      << "\" nodataColor=\"\">\n"
      << "      <rastershader>\n"
      << "        <colorrampshader colorRampType=\"" << (mask ? "EXACT" : "DISCRETE")
      << "\" classificationMode=\"1\" clip=\"0\" minimumValue=\"" << number(lo) << "\" maximumValue=\""
      << number(hi) << "\" labelPrecision=\"4\">\n";
  for (const RasterClass& c : classes)
    out << "          <item value=\"" << number(c.upper) << "\" label=\"" << qgis::xml_escaped(c.label) << "\" color=\""
        << c.colour << "\" alpha=\"" << c.alpha << "\"/>\n";
  out << "        </colorrampshader>\n"
      << "      </rastershader>\n"
      << "    </rasterrenderer>\n"
      << "    <brightnesscontrast brightness=\"0\" contrast=\"0\"/>\n"
      << "    <huesaturation saturation=\"0\" colorizeOn=\"0\"/>\n"
      << "    <rasterresampler maxOversampling=\"2\"/>\n"
      << "  </pipe>\n";
  return out.str();
}

void write_qgis_style(const std::filesystem::path& tif, const RasterStyle& s) {
  std::filesystem::path qml = tif;
  qml.replace_extension(".qml");
  AtomicOutput file(qml);
  {
    std::ofstream out(file.temporary());
    out << "<!DOCTYPE qgis PUBLIC 'http://mrcc.com/qgis.dtd' 'SYSTEM'>\n"
        << "<qgis version=\"3.22.16\" styleCategories=\"AllStyleCategories\">\n"
        << raster_style_elements(s) << "  <blendMode>0</blendMode>\n"
        << "</qgis>\n";
    if (!out) throw std::runtime_error(qml.string() + ": cannot write the QGIS style");
  }
  file.commit();
}

}  // namespace tideplan
