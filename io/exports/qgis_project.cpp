#include "io/exports/qgis_project.hpp"

#include <cctype>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include <ogr_spatialref.h>

#include "io/atomic_output.hpp"
#include "io/exports/qgis_symbols.hpp"

namespace tideplan {
namespace {

using qgis::xml_escaped;

std::string layer_id(const std::string& name, std::size_t k) {
  std::string id;
  for (char c : name) id += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return id + "_" + std::to_string(k);
}

// QGIS looks a CRS up by its authority code first, then by its WKT.
std::string srs(const std::string& wkt) {
  std::string authid;
  OGRSpatialReference s;
  if (s.importFromWkt(wkt.c_str()) == OGRERR_NONE) {
    const char* name = s.GetAuthorityName(nullptr);
    const char* code = s.GetAuthorityCode(nullptr);
    if (name && code) authid = std::string(name) + ":" + code;
  }
  return "<spatialrefsys nativeFormat=\"Wkt\"><wkt>" + xml_escaped(wkt) + "</wkt>" +
         (authid.empty() ? "" : "<authid>" + authid + "</authid>") + "</spatialrefsys>";
}

std::string extent(const PlaneGrid& g) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "<extent><xmin>%.3f</xmin><ymin>%.3f</ymin><xmax>%.3f</xmax><ymax>%.3f</ymax></extent>",
                g.x0_m - g.dx_m / 2, g.y0_m - g.dy_m / 2, g.x0_m + (g.nx - 0.5) * g.dx_m, g.y0_m + (g.ny - 0.5) * g.dy_m);
  return buf;
}

// QGIS stores times as ISO 8601; with the Z it reads them as UTC.
std::string iso(UtcSeconds t) { return format_iso8601(t, true); }

std::string wkb_type(const std::string& geometry) {
  if (geometry == "Point") return "Point";
  if (geometry == "Line") return "MultiLineString";
  return "MultiPolygon";
}

std::string map_layer(const ProjectLayer& l, const std::string& id, const QgisProject& p) {
  std::string out;
  if (l.raster) {
    out = "<maplayer type=\"raster\" styleCategories=\"AllStyleCategories\" hasScaleBasedVisibilityFlag=\"0\" "
          "minScale=\"1e+08\" maxScale=\"0\" refreshOnNotifyEnabled=\"0\" autoRefreshEnabled=\"0\" autoRefreshTime=\"0\">";
  } else {
    out = "<maplayer type=\"vector\" geometry=\"" + l.geometry + "\" wkbType=\"" + wkb_type(l.geometry) +
          "\" labelsEnabled=\"" + (l.labels ? "1" : "0") +
          "\" styleCategories=\"AllStyleCategories\" hasScaleBasedVisibilityFlag=\"0\" minScale=\"1e+08\" "
          "maxScale=\"0\" readOnly=\"0\" simplifyDrawingHints=\"0\" simplifyLocal=\"1\" simplifyDrawingTol=\"1\" "
          "simplifyAlgorithm=\"0\" simplifyMaxScale=\"1\" refreshOnNotifyEnabled=\"0\" autoRefreshEnabled=\"0\" "
          "autoRefreshTime=\"0\">";
  }
  out += extent(p.grid) + "<id>" + id + "</id><datasource>./" + xml_escaped(l.source) + "</datasource><layername>" +
         xml_escaped(l.name) + "</layername><srs>" + srs(p.crs_wkt) + "</srs>";
  out += l.raster ? "<provider>gdal</provider>" : "<provider encoding=\"UTF-8\">ogr</provider>";
  if (l.raster && std::isfinite(l.from) && std::isfinite(l.to))
    out += "<temporal enabled=\"1\" mode=\"0\" fetchMode=\"0\"><fixedRange><start>" + iso(l.from) + "</start><end>" +
           iso(l.to) + "</end></fixedRange></temporal>";
  out += l.style + "<blendMode>0</blendMode></maplayer>\n";
  return out;
}

}  // namespace

void write_qgis_project(const std::filesystem::path& path, const QgisProject& p) {
  std::string tree, layers;
  std::size_t k = 0;
  for (const ProjectGroup& g : p.groups) {
    tree += "<layer-tree-group name=\"" + xml_escaped(g.name) + "\" checked=\"Qt::Checked\" expanded=\"" +
            (g.expanded ? "1" : "0") + "\"><customproperties/>";
    for (const ProjectLayer& l : g.layers) {
      const std::string id = layer_id(l.name, k++);
      tree += "<layer-tree-layer id=\"" + id + "\" name=\"" + xml_escaped(l.name) + "\" source=\"./" +
              xml_escaped(l.source) + "\" providerKey=\"" + (l.raster ? "gdal" : "ogr") + "\" checked=\"" +
              (l.visible ? "Qt::Checked" : "Qt::Unchecked") + "\" expanded=\"0\"><customproperties/></layer-tree-layer>\n";
      layers += map_layer(l, id, p);
    }
    tree += "</layer-tree-group>\n";
  }
  const std::string crs = srs(p.crs_wkt);
  AtomicOutput file(path);
  {
    std::ofstream out(file.temporary());
    out << "<!DOCTYPE qgis PUBLIC 'http://mrcc.com/qgis.dtd' 'SYSTEM'>\n"
        << "<qgis projectname=\"" << xml_escaped(p.title) << "\" version=\"3.22.16-Białowieża\">\n"
        << "<homePath path=\"\"/>\n<title>" << xml_escaped(p.title) << "</title>\n"
        << "<projectFlags set=\"\"/>\n"
        << "<projectCrs>" << crs << "</projectCrs>\n"
        << "<layer-tree-group><customproperties/>\n" << tree << "</layer-tree-group>\n"
        << "<mapcanvas annotationsVisible=\"1\" name=\"theMapCanvas\"><units>meters</units>" << extent(p.grid)
        << "<rotation>0</rotation><destinationsrs>" << crs << "</destinationsrs><rendermaptile>0</rendermaptile></mapcanvas>\n"
        << "<projectlayers>\n" << layers << "</projectlayers>\n"
        << "<ProjectTimeSettings timeStepUnit=\"min\" timeStep=\"1\" frameRate=\"4\" cumulativeTemporalRange=\"0\">"
        << "<TemporalRange><start>" << iso(p.time_from) << "</start><end>" << iso(p.time_to) << "</end></TemporalRange>"
        << "</ProjectTimeSettings>\n"
        << "<projectMetadata><identifier></identifier><parentidentifier></parentidentifier><language></language>"
        << "<type>dataset</type><title>" << xml_escaped(p.title) << "</title><abstract>" << xml_escaped(p.note)
        << "</abstract><links/><author>tideplan</author></projectMetadata>\n"
        << "<properties>"
        << "<Paths><Absolute type=\"bool\">false</Absolute></Paths>"
        << "<SpatialRefSys><ProjectionsEnabled type=\"int\">1</ProjectionsEnabled></SpatialRefSys>"
        << "<Measurement><DistanceUnits type=\"QString\">meters</DistanceUnits><AreaUnits type=\"QString\">m2</AreaUnits></Measurement>"
        << "<TemporalControllerWidget><NavigationMode type=\"int\">1</NavigationMode>"
        << "<StartDateTime type=\"QString\">" << iso(p.time_from) << "</StartDateTime>"
        << "<EndDateTime type=\"QString\">" << iso(p.time_to) << "</EndDateTime></TemporalControllerWidget>"
        << "</properties>\n"
        << "</qgis>\n";
    if (!out) throw std::runtime_error(path.string() + ": cannot write the QGIS project");
  }
  file.commit();
}

}  // namespace tideplan
