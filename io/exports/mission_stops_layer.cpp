#include "io/exports/mission_stops_layer.hpp"

#include <cmath>
#include <memory>

#include "io/exports/ogr_layer.hpp"

namespace tideplan {
namespace {

void set_iso(OGRFeature* f, const char* field, UtcSeconds t) {
  if (std::isfinite(t)) f->SetField(field, format_iso8601(t).c_str());
}

}  // namespace

void write_mission_stops(GDALDataset& ds, OGRSpatialReference& srs, const MissionProducts& m) {
  OgrLayer sites(ds, "mission_sites", wkbPolygon, srs,
                 {{"seq", OFTInteger}, {"name", OFTString}, {"radius_m", OFTReal}, {"survey_s", OFTReal},
                  {"window_start", OFTDateTime}, {"window_end", OFTDateTime}});
  OgrLayer stops(ds, "mission_stops", wkbPoint, srs,
                 {{"schedule", OFTString}, {"seq", OFTInteger}, {"stop", OFTString}, {"arrival", OFTDateTime},
                  {"survey_start", OFTDateTime}, {"survey_end", OFTDateTime}, {"arrival_iso", OFTString},
                  {"survey_start_iso", OFTString}, {"survey_end_iso", OFTString}, {"wait_s", OFTReal},
                  {"window_met", OFTInteger}, {"leg_length_m", OFTReal}});
  if (m.schedules.empty()) return;
  const std::vector<MissionStop>& places = m.schedules.front().stops;
  for (std::size_t k = 0; k < places.size(); ++k) {
    const MissionStop& p = places[k];
    OGRFeature* f = sites.feature();
    f->SetField("seq", static_cast<int>(k + 1));
    f->SetField("name", p.name.c_str());
    f->SetField("radius_m", p.radius_m);
    f->SetField("survey_s", p.survey_s);
    set_time(f, "window_start", p.window_start);
    set_time(f, "window_end", p.window_end);
    // The disc as a 72-gon: 0.1 % short of the radius, finer than any grid's cell.
    OGRLinearRing ring;
    for (int a = 0; a <= 72; ++a) {
      const double th = 2 * M_PI * (a % 72) / 72.0;
      ring.addPoint(p.x_m + p.radius_m * std::cos(th), p.y_m + p.radius_m * std::sin(th));
    }
    OGRPolygon disc;
    disc.addRing(&ring);
    f->SetGeometry(&disc);
    sites.add(f);
  }
  for (const MissionSchedule& s : m.schedules)
    for (std::size_t k = 0; k < s.stops.size(); ++k) {
      const MissionStop& p = s.stops[k];
      OGRFeature* f = stops.feature();
      f->SetField("schedule", s.name.c_str());
      f->SetField("seq", static_cast<int>(k + 1));
      f->SetField("stop", p.name.c_str());
      set_time(f, "arrival", p.arrival);
      set_time(f, "survey_start", p.survey_start);
      set_time(f, "survey_end", p.survey_end);
      set_iso(f, "arrival_iso", p.arrival);
      set_iso(f, "survey_start_iso", p.survey_start);
      set_iso(f, "survey_end_iso", p.survey_end);
      set_number(f, "wait_s", p.wait_s());
      if (!std::isnan(p.arrival)) f->SetField("window_met", p.window_met() ? 1 : 0);
      set_number(f, "leg_length_m", p.leg_length_m);
      OGRPoint pt(p.x_m, p.y_m);
      f->SetGeometry(&pt);
      stops.add(f);
    }
}

}  // namespace tideplan
