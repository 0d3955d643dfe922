#include "io/exports/vector_styles.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "io/exports/qgis_symbols.hpp"

namespace tideplan {
namespace {

using qgis::Colour;

// Distinct colours per plan (ColorBrewer Set1), the best deployment in black.
Colour plan_colour(std::size_t k, int alpha = 255) {
  static const Colour set1[] = {{228, 26, 28}, {55, 126, 184}, {77, 175, 74}, {152, 78, 163}, {255, 127, 0}, {166, 86, 40}};
  Colour c = set1[k % 6];
  c.a = alpha;
  return c;
}

std::string plan_of(const std::string& trajectory) { return trajectory.substr(0, trajectory.find('/')); }

std::vector<std::string> plans(const VectorProducts& v) {
  std::vector<std::string> out;
  auto add = [&](const std::string& p) {
    if (std::find(out.begin(), out.end(), p) == out.end()) out.push_back(p);
  };
  for (const auto& t : v.trajectories)
    if (t.plan_index >= 0) add(plan_of(t.name));
  for (const auto* r : v.rendezvous) add(r->plan);
  return out;
}

std::size_t plan_index(const std::vector<std::string>& all, const std::string& plan) {
  return std::find(all.begin(), all.end(), plan) - all.begin();
}

// A mission's legs: the optimal schedule's in dark blue, the greedy comparison's dashed orange.
Colour mission_colour(const std::string& plan) {
  return plan == kOptimalLegsPlan ? Colour{0, 70, 150} : Colour{230, 120, 0};
}

VectorLayerStyle trajectories(const VectorProducts& v, const std::vector<std::string>& all) {
  std::vector<qgis::Category> cats;
  for (const auto& t : v.trajectories) {
    const std::string k = std::to_string(cats.size());
    const std::string plan = plan_of(t.name), rest = t.name.substr(t.name.find('/') + 1);
    const bool best = plan == "deployment";
    const bool leg = plan == kOptimalLegsPlan || plan == kGreedyLegsPlan;
    const bool leader = t.role == TrajectoryRole::leader;
    const Colour c = best ? Colour{20, 20, 20} : leg ? mission_colour(plan) : plan_colour(plan_index(all, plan));
    const std::string label = best ? "best deployment (" + rest + ")" : leg ? plan + " leg " + rest : t.name;
    // The optimal legs wider than the greedy ones drawn over them: both show where they agree.
    const double width = plan == kOptimalLegsPlan ? 1.4 : leader && plan != kGreedyLegsPlan ? 0.9 : 0.6;
    cats.push_back({t.name, label, qgis::line_symbol(k, c, width, !leader || plan == kGreedyLegsPlan, true)});
  }
  return {"trajectories", "Line",
          "optimal paths, one colour per plan (the best deployment black, mission legs blue, greedy legs dashed orange), "
          "followers dashed",
          qgis::categorized_renderer("name", cats) + qgis::labeling("name", false, true, {40, 40, 40}, 7) +
              qgis::utc_fields({"departure", "arrival"}),
          true};
}

VectorLayerStyle trajectory_points(const VectorProducts& v) {
  double t0 = std::numeric_limits<double>::infinity(), t1 = -t0;
  for (const auto& t : v.trajectories)
    for (const auto& p : t.path.points) t0 = std::min(t0, p.time), t1 = std::max(t1, p.time);
  if (!(t0 < t1)) t0 = 0, t1 = 1;
  // epoch() is in milliseconds: viridis from the first point's time to the last's.
  char expr[160];
  std::snprintf(expr, sizeof expr, "ramp_color('Viridis', scale_linear(epoch(\"time_utc\"), %.0f, %.0f, 0, 1))",
                t0 * 1000.0, t1 * 1000.0);
  return {"trajectory_points", "Point",
          "the vehicles' positions in time (viridis, earliest dark); the temporal controller steps through them",
          qgis::single_symbol_renderer(qgis::stacked_marker_symbol(
              "0", {qgis::marker_layer("circle", {68, 1, 84}, {255, 255, 255, 160}, 1.8, false, expr)})) +
              qgis::utc_fields({"time"}) + qgis::temporal_instants("time_utc", true),
          false};
}

VectorLayerStyle isochrones() {
  return {"isochrones", "Line", "lines of equal time to target, labelled with the time",
          qgis::single_symbol_renderer(qgis::line_symbol("0", {33, 102, 172}, 0.35, false, false)) +
              qgis::labeling("level_label", false, true, {33, 102, 172}, 7) + qgis::utc_fields({"departure"}),
          true};
}

VectorLayerStyle rendezvous(const VectorProducts& v, const std::vector<std::string>& all, bool bands) {
  std::vector<qgis::Category> cats;
  for (const auto* r : v.rendezvous) {
    if (!r->leader_reachable) continue;
    const std::string k = std::to_string(cats.size());
    const std::size_t p = plan_index(all, r->plan) * 2 + cats.size();  // followers of one plan differ too
    const std::string sym = bands ? qgis::fill_symbol(k, plan_colour(p, 80), plan_colour(p), 0.3)
                                  : qgis::line_symbol(k, plan_colour(p), 0.6, true, false);
    cats.push_back({r->plan + "/" + r->follower, r->plan + "/" + r->follower, sym});
  }
  const std::string attr = "\"plan\" || '/' || \"follower\"";
  const std::string times = qgis::utc_fields({"leader_departure", "leader_arrival"});
  if (bands)
    return {"rendezvous_bands", "Polygon", "where a follower leaving with the leader arrives within the band (semi-transparent)",
            qgis::categorized_renderer(attr, cats) + times, false};
  return {"rendezvous_level_sets", "Line", "where a follower leaving with the leader arrives exactly with it",
          qgis::categorized_renderer(attr, cats) + times, false};
}

VectorLayerStyle target(const VectorProducts& v) {
  // The disc itself, drawn to scale (diameter in map units), and a cross at its centre.
  return {"target", "Point", "the target disc, to scale",
          qgis::single_symbol_renderer(qgis::stacked_marker_symbol(
              "0", {qgis::marker_layer("circle", {228, 26, 28, 40}, {228, 26, 28}, 2 * v.target.radius_m, true),
                    qgis::marker_layer("cross2", {228, 26, 28}, {228, 26, 28}, 3, false)})) +
              qgis::labeling("name", false, false, {228, 26, 28}, 8),
          true};
}

VectorLayerStyle departures() {
  return {"departure_points", "Point", "where the vehicles leave: the best deployment (star), leaders, followers",
          qgis::categorized_renderer(
              "kind", {{"deployment", "best deployment", qgis::marker_symbol("0", "star", {255, 200, 0}, {20, 20, 20}, 5)},
                       {"leader", "leader", qgis::marker_symbol("1", "triangle", {255, 255, 255}, {20, 20, 20}, 3.5)},
                       {"follower", "follower", qgis::marker_symbol("2", "square", {255, 255, 255}, {20, 20, 20}, 3)}}) +
              qgis::labeling("name", false, false, {20, 20, 20}, 7) + qgis::utc_fields({"time"}),
          true};
}

VectorLayerStyle mission_sites() {
  return {"mission_sites", "Polygon", "the mission's survey sites and recovery area, to scale",
          qgis::single_symbol_renderer(qgis::fill_symbol("0", {0, 70, 150, 50}, {0, 70, 150}, 0.4)) +
              qgis::labeling("name", false, false, {0, 70, 150}, 8) + qgis::utc_fields({"window_start", "window_end"}),
          true};
}

VectorLayerStyle mission_stops() {
  return {"mission_stops", "Point", "per schedule and stop: arrival, wait and survey times (optimal blue, greedy orange)",
          qgis::categorized_renderer(
              "schedule", {{"optimal", "optimal schedule", qgis::marker_symbol("0", "circle", mission_colour(kOptimalLegsPlan), {255, 255, 255}, 3)},
                           {"greedy", "greedy schedule", qgis::marker_symbol("1", "circle", mission_colour(kGreedyLegsPlan), {255, 255, 255}, 2.2)}}) +
              qgis::labeling("\"stop\" || ' ' || substr(\"survey_start_iso\", 12, 5)", true, false, {20, 20, 20}, 7) +
              qgis::utc_fields({"arrival", "survey_start", "survey_end"}),
          true};
}

VectorLayerStyle land() {
  return {"land", "Polygon", "obstacles at the window start: land, dry flats and water too shallow",
          qgis::single_symbol_renderer(qgis::fill_symbol("0", {222, 214, 194}, {150, 140, 120}, 0.2)), false};
}

}  // namespace

std::string VectorLayerStyle::qml() const {
  return std::string("<!DOCTYPE qgis PUBLIC 'http://mrcc.com/qgis.dtd' 'SYSTEM'>\n") +
         "<qgis version=\"3.22.16-Białowieża\" styleCategories=\"AllStyleCategories\" labelsEnabled=\"" +
         (labels ? "1" : "0") + "\">\n" + body + "\n</qgis>\n";
}

std::vector<VectorLayerStyle> vector_layer_styles(const VectorProducts& v) {
  const std::vector<std::string> all = plans(v);
  std::vector<VectorLayerStyle> out{trajectories(v, all), trajectory_points(v), isochrones(),
                                    rendezvous(v, all, false), rendezvous(v, all, true), target(v), departures()};
  if (v.mission) out.insert(out.end(), {mission_sites(), mission_stops()});
  if (!v.land.empty()) out.push_back(land());
  return out;
}

}  // namespace tideplan
