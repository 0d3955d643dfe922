#include "io/exports/export_project.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "io/artefacts/artefact_names.hpp"

namespace tideplan {
namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::string stem(const std::string& file) { return file.substr(0, file.rfind('.')); }

ProjectLayer raster_layer(const WrittenRaster& r, const std::string& name, bool visible) {
  ProjectLayer l;
  l.name = name;
  l.source = r.file;
  l.style = raster_style_elements(r.style);
  l.visible = visible;
  return l;
}

// About one layer per hour of the window: each shows its band of V while the temporal
// controller is between its departure and the next layer's.
void value_layers(const WrittenRaster& r, const std::string& vehicle, ProjectGroup& group) {
  const std::size_t n = r.departures.size();
  if (n == 0) return;
  const double step_s = n > 1 ? r.departures[1] - r.departures[0] : 3600;
  const std::size_t every = std::max<std::size_t>(1, std::size_t(std::lround(3600.0 / step_s)));
  for (std::size_t k = 0; k < n; k += every) {
    WrittenRaster band = r;
    band.style.band = int(k) + 1;
    ProjectLayer l = raster_layer(band, "V " + vehicle + ", leaving " + format_iso8601(r.departures[k]), false);
    l.from = r.departures[k];
    l.to = k + every < n ? r.departures[k + every] : r.departures[k] + every * step_s;
    group.layers.push_back(std::move(l));
  }
  group.expanded = false;
}

// The decision maps an analyst looks at first, in this order and by these names; any other
// map product follows under its own title.
const char* kMapNames[][2] = {{"time_to_target.tif", "time to target V(t*, x)"},
                              {"deploy_time.tif", "best departure time t*"},
                              {"arrival_time.tif", "arrival time t* + V"},
                              {"velocity_gain.tif", "velocity gain"}};

// The ensemble's maps (planners/ensemble_products.cpp names them).
bool ensemble_map(const std::string& file) {
  for (const char* prefix : {"robust_", "ensemble_", "central_plan_", "deadline_probability"})
    if (file.rfind(prefix, 0) == 0) return true;
  return false;
}

bool known_map(const std::string& file) {
  for (const auto& [f, name] : kMapNames)
    if (file == f) return true;
  return false;
}

}  // namespace

QgisProject export_project(const ExportProvenance& prov, const VectorProducts& v,
                           const std::vector<VectorLayerStyle>& vector_styles, const std::vector<WrittenRaster>& rasters) {
  QgisProject p;
  p.title = "tideplan " + prov.scenario + (prov.synthetic ? " (SYNTHETIC forecast)" : "");
  p.note = (prov.synthetic ? std::string("SYNTHETIC FORECAST: these products are made from a synthetic forecast "
                                         "(tideplan-synth-forecast), not from an estuary model's; not for operations. ")
                           : std::string()) +
           "Scenario " + prov.scenario + ", vehicle " + prov.vehicle_name + ", window " +
           format_iso8601(prov.window_start) + " to " + format_iso8601(prov.window_last_departure) + "; forecast ";
  for (std::size_t k = 0; k < prov.forecast_files.size(); ++k)
    p.note += (k ? "; " : "") + prov.forecast_files[k] + " (sha256 " + prov.forecast_sha256[k] + ")";
  p.note += "; tideplan " + prov.version + " (commit " + prov.git_commit + "), exported " + prov.created +
            ". Times are UTC; each time field F of the GeoPackage has F_utc beside it for QGIS.";
  p.crs_wkt = v.crs_wkt;
  p.grid = v.grid;

  p.time_from = std::numeric_limits<double>::infinity(), p.time_to = -p.time_from;
  for (const auto& t : v.trajectories)
    for (const auto& q : t.path.points) p.time_from = std::min(p.time_from, q.time), p.time_to = std::max(p.time_to, q.time);
  if (!(p.time_from <= p.time_to)) p.time_from = p.time_to = prov.window_start;

  auto vector_layer = [&](const std::string& table, const std::string& name) {
    for (const VectorLayerStyle& s : vector_styles)
      if (s.layer == table) {
        ProjectLayer l;
        l.name = name;
        l.source = std::string(artefacts::kGeoPackage) + "|layername=" + table;
        l.raster = false;
        l.geometry = s.geometry;
        l.style = s.body;
        l.labels = s.labels;
        return l;
      }
    throw std::logic_error("no style for the GeoPackage layer " + table);
  };

  ProjectGroup plans{"Plans: paths, departures, target, isochrones", {}};
  for (const auto& [table, name] : std::vector<std::pair<std::string, std::string>>{
           {"departure_points", "departure points"},
           {"target", "target"},
           {"trajectory_points", "trajectory points (temporal)"},
           {"trajectories", "trajectories"},
           {"isochrones", "isochrones (time to target)"}})
    plans.layers.push_back(vector_layer(table, name));

  ProjectGroup rendezvous{"Rendezvous", {}};
  if (!v.rendezvous.empty()) {
    rendezvous.layers.push_back(vector_layer("rendezvous_level_sets", "same-time arrival lines"));
    rendezvous.layers.push_back(vector_layer("rendezvous_bands", "arrival bands (within eps)"));
  }
  ProjectGroup mission{"Mission: sites, stops and total time", {}};
  if (v.mission) {
    mission.layers.push_back(vector_layer("mission_stops", "stops (arrival, wait, survey)"));
    mission.layers.push_back(vector_layer("mission_sites", "survey sites and recovery area"));
  }
  ProjectGroup ensemble{"Ensemble: robust departure, odds and where the central plan is fragile", {}};
  ProjectGroup maps{"Decision maps", {}};
  ProjectGroup values{"Value function per departure", {}};
  for (const auto& [file, name] : kMapNames)
    for (const WrittenRaster& r : rasters)
      if (r.file == file) maps.layers.push_back(raster_layer(r, name, maps.layers.empty()));
  for (const WrittenRaster& r : rasters) {
    if (ends_with(r.file, "_band.tif"))
      rendezvous.layers.push_back(raster_layer(r, stem(r.file) + ": leave with the leader, arrive within eps", false));
    else if (ends_with(r.file, "_tr.tif"))
      rendezvous.layers.push_back(raster_layer(r, stem(r.file) + ": departure to arrive with the leader", false));
    else if (r.file == "value.tif")
      value_layers(r, prov.vehicle_name, values);
    else if (r.file.rfind("value_", 0) == 0)
      value_layers(r, stem(r.file).substr(6), values);
    else if (ensemble_map(r.file))
      ensemble.layers.push_back(raster_layer(r, r.title.empty() ? stem(r.file) : r.title, r.file == "robust_deploy_time.tif"));
    else if (r.file.rfind("mission_", 0) == 0)
      mission.layers.push_back(raster_layer(r, r.title.empty() ? stem(r.file) : r.title, r.file == "mission_time.tif"));
    else if (!known_map(r.file))
      maps.layers.push_back(raster_layer(r, r.title.empty() ? stem(r.file) : r.title, false));
  }
  ProjectGroup inputs{"Inputs", {}};
  if (!v.land.empty()) inputs.layers.push_back(vector_layer("land", "land and obstacles at the window start"));

  for (ProjectGroup* g : {&plans, &mission, &ensemble, &rendezvous, &maps, &values, &inputs})
    if (!g->layers.empty()) p.groups.push_back(std::move(*g));
  return p;
}

}  // namespace tideplan
