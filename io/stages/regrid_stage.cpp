#include "io/stages/regrid_stage.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/errors.hpp"
#include "core/flow/flow_regrid.hpp"
#include "core/flow/water_clearance.hpp"
#include "io/log.hpp"
#include "io/scenario/operational_area.hpp"
#include "io/geo/polygon_raster.hpp"
#include "io/geo/projection.hpp"

namespace tideplan {
namespace {

std::string extent_text(const double e[4]) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "lon %.4f to %.4f, lat %.4f to %.4f", e[0], e[1], e[2], e[3]);
  return buf;
}

// Model cell centres in the plane; NaN where the model places none.
void project_centres(const ModelGrid& g, const Projection& proj, std::vector<double>& x, std::vector<double>& y) {
  x = g.lon_deg;
  y = g.lat_deg;
  std::vector<std::uint8_t> missing(g.size());
  for (std::size_t p = 0; p < g.size(); ++p)
    if ((missing[p] = !(std::isfinite(x[p]) && std::isfinite(y[p])))) x[p] = y[p] = 0;
  proj.to_plane(x, y);
  for (std::size_t p = 0; p < g.size(); ++p)
    if (missing[p]) x[p] = y[p] = std::nan("");
}

// What the regrid allocates per node besides the flow field: interpolation weights (4 model
// cells each), grid angles, lon/lat, clearances and obstacle flags.
constexpr double kRegridBytesPerNode = 96;

// The grid's size is known from the scenario and the model's extent alone: a grid too large
// for memory is refused here, before any per-node buffer exists (the forecast, read already,
// was checked by ingest).
void check_grid_memory(const Scenario& s, const ModelForecast& f, const double extent[4]) {
  const OperationalGridSize g = operational_grid_size(s.area, extent);
  const double n = g.nodes(), nt = double(f.times.size()), m = double(f.grid.size());
  char what[200];
  std::snprintf(what, sizeof what, ": key 'area.resolution_m': a grid of %.4g x %.4g nodes at %g m over %.0f times, with the forecast,",
                g.nx, g.ny, s.area.resolution_m, nt);
  s.check_memory(n * nt * (3 * sizeof(float) + 1) + n * kRegridBytesPerNode + m * nt * ModelState::kBytesPerValue,
                 s.file.string() + what, "use a coarser area.resolution_m or a smaller area");
}

}  // namespace

FlowField regrid_forecast(const Scenario& s, const ModelForecast& f) {
  double extent[4];
  model_geographic_extent(f.grid, extent);
  check_grid_memory(s, f, extent);
  const OperationalArea area = make_operational_area(s.area, extent);
  const Projection proj(area.crs);
  FlowField flow;
  flow.grid = area.grid;
  flow.crs_wkt = proj.wkt();
  flow.times = f.times;
  const PlaneGrid& g = flow.grid;
  Log::info("grid " + std::to_string(g.nx) + " x " + std::to_string(g.ny) + " at " +
            std::to_string(static_cast<int>(g.dx_m)) + " m in " + area.crs + ", " + std::to_string(f.times.size()) +
            " times");

  std::vector<double> mx, my;
  project_centres(f.grid, proj, mx, my);
  const CurvilinearInterpolation interp = build_curvilinear_interpolation(f.grid.rows, f.grid.cols, mx, my, g);

  RegridPlan plan;
  plan.interpolation = &interp;
  plan.rules = {s.obstacles.model_land, s.obstacles.outside_model, s.vehicle.min_depth_m};
  plan.east_cos.resize(g.size());
  plan.east_sin.resize(g.size());
  std::vector<double> lon(g.size()), lat(g.size());
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) lon[g.index(i, j)] = g.x(i), lat[g.index(i, j)] = g.y(j);
  proj.to_geo(lon, lat);
  const std::vector<double> east = proj.grid_rotations_rad(lon, lat);
  std::size_t in_model = 0;
  for (std::size_t n = 0; n < g.size(); ++n) {
    in_model += interp.inside[n];
    plan.east_cos[n] = static_cast<float>(std::cos(east[n]));
    plan.east_sin[n] = static_cast<float>(std::sin(east[n]));
  }
  if (in_model == 0)
    throw InputError(s.file.string() + ": key 'area': the operational area lies outside the model domain, which covers " +
                     extent_text(extent) + " (forecast " + (f.sources.empty() ? std::string("") : f.sources.front()) + ")");
  Log::info(std::to_string(100 * in_model / g.size()) + " % of the grid lies within the model");

  // Obstacles at every time, each as a water clearance; the smallest is that of their union.
  const double far_m = kClearanceCells * std::min(g.dx_m, g.dy_m);
  plan.grid = g;
  plan.fixed_clearance.assign(g.size(), static_cast<float>(far_m));
  auto add = [&](const std::vector<float>& c) {
    for (std::size_t n = 0; n < g.size(); ++n) plan.fixed_clearance[n] = std::min(plan.fixed_clearance[n], c[n]);
  };
  auto add_flags = [&](const std::vector<std::uint8_t>& flags) {
    std::vector<float> c;
    clearance_from_flags(g, flags.data(), kClearanceCells, c);
    add(c);
  };
  if (!area.outside.empty()) add_flags(area.outside);
  if (s.obstacles.outside_model) {
    std::vector<std::uint8_t> outside(g.size());
    for (std::size_t n = 0; n < g.size(); ++n) outside[n] = !interp.inside[n];
    add_flags(outside);
  }
  if (!s.obstacles.land_polygons.empty())
    add(polygon_clearance(s.obstacles.land_polygons, g, flow.crs_wkt, "obstacles.land_polygons", far_m));
  for (std::size_t k = 0; k < s.obstacles.exclusion_zones.size(); ++k)
    add(polygon_clearance(s.obstacles.exclusion_zones[k], g, flow.crs_wkt,
                          "obstacles.exclusion_zones[" + std::to_string(k) + "]", far_m));
  const bool has_depth = !f.grid.bed_depth_m.empty();
  if (s.vehicle.min_depth_m > 0 && !has_depth)
    Log::warn("vehicle.min_depth_m is set but the forecast has no bed depth: shallow water is not an obstacle");

  const std::size_t n = g.size(), m = f.grid.size(), nt = f.times.size();
  // The forecast is in memory already; the flow field comes on top (u, v, clearance and an obstacle flag).
  char grid_text[120];
  std::snprintf(grid_text, sizeof grid_text, "a grid of %d x %d nodes at %.0f m over %zu times, with the forecast,",
                g.nx, g.ny, g.dx_m, nt);
  s.check_memory(double(n) * double(nt) * (3 * sizeof(float) + 1) + double(m) * double(nt) * ModelState::kBytesPerValue,
                 s.file.string() + ": key 'area': " + grid_text, "use a coarser area.resolution_m or a smaller area");
  flow.u_mps.resize(n * nt);
  flow.v_mps.resize(n * nt);
  flow.obstacle.resize(n * nt);
  flow.clearance_m.resize(n * nt);
  const bool has_level = !f.state.water_level_m.empty();
  Progress progress("regrid");
  std::size_t done = 0;
#pragma omp parallel for schedule(dynamic)
  for (std::size_t k = 0; k < nt; ++k) {
    regrid_time(plan, &f.state.east_mps[k * m], &f.state.north_mps[k * m], &f.state.wet[k * m],
                has_level ? &f.state.water_level_m[k * m] : nullptr, has_depth ? f.grid.bed_depth_m.data() : nullptr,
                &flow.u_mps[k * n], &flow.v_mps[k * n], &flow.clearance_m[k * n], &flow.obstacle[k * n]);
#pragma omp critical(regrid_progress)
    progress.update(double(++done) / nt);
  }
  progress.finish();
  return flow;
}

}  // namespace tideplan
