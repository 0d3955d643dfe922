#include "io/exports/qgis_style.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

#include "io/atomic_output.hpp"

namespace tideplan {
namespace {

struct Stop {
  double at;  // 0..1 along the ramp
  const char* colour;
};

std::vector<Stop> stops(ColourRamp ramp) {
  switch (ramp) {
    case ColourRamp::diverging:
      return {{0, "#2166ac"}, {0.25, "#67a9cf"}, {0.5, "#f7f7f7"}, {0.75, "#ef8a62"}, {1, "#b2182b"}};
    case ColourRamp::mask: return {{0, "#00000000"}, {1, "#e41a1c"}};
    case ColourRamp::sequential:
    default:
      return {{0, "#440154"}, {0.25, "#3b528b"}, {0.5, "#21918c"}, {0.75, "#5ec962"}, {1, "#fde725"}};
  }
}

std::string number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

std::string raster_style_elements(const RasterStyle& s) {
  std::ostringstream out;
  const bool mask = s.ramp == ColourRamp::mask;
  out << "  <pipe>\n"
      << "    <rasterrenderer type=\"singlebandpseudocolor\" band=\"" << s.band << "\" opacity=\"" << (mask ? "0.6" : "1")
      << "\" alphaBand=\"-1\" classificationMin=\"" << number(s.min) << "\" classificationMax=\"" << number(s.max)
      << "\" nodataColor=\"\">\n"
      << "      <rastershader>\n"
      << "        <colorrampshader colorRampType=\"" << (mask ? "EXACT" : "INTERPOLATED")
      << "\" classificationMode=\"1\" clip=\"0\" minimumValue=\"" << number(s.min) << "\" maximumValue=\""
      << number(s.max) << "\">\n";
  for (const Stop& st : stops(s.ramp)) {
    const double v = s.min + st.at * (s.max - s.min);
    std::string colour = st.colour;
    const std::string alpha = colour.size() == 9 ? "0" : "255";
    colour = colour.substr(0, 7);
    out << "          <item value=\"" << number(v) << "\" label=\"" << number(v) << (s.units.empty() ? "" : " ")
        << s.units << "\" color=\"" << colour << "\" alpha=\"" << alpha << "\"/>\n";
  }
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
