#include "synthetic/sado_forecast_file.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <map>
#include <memory>
#include <vector>

#include <omp.h>

#include "core/errors.hpp"
#include "io/log.hpp"
#include "synthetic/delft3d_map_writer.hpp"
#include "synthetic/sado_synthetic_model.hpp"
#include "synthetic/synthetic_forecast.hpp"
#include "tideplan/version.hpp"

namespace tideplan {
namespace {

// The full synthetic product runs 12 days from this instant every 10 minutes; a scenario
// asks for the part it needs.
const UtcSeconds kProductStart = *parse_iso8601("2018-09-10T00:00Z");
constexpr double kProductSpanS = 12 * 86400.0;

}  // namespace

void write_synthetic_sado_forecast(const Scenario& s) {
  const auto& syn = s.forecast.synthetic;
  if (!syn.enabled) {
    Log::info("forecast.synthetic.enabled is false: nothing to generate");
    return;
  }
  if (syn.start < kProductStart || syn.start + syn.duration_s > kProductStart + kProductSpanS + 1e-6)
    throw InputError(s.file.string() + ": key 'forecast.synthetic.start'/'duration': expected a span within " +
                     format_iso8601(kProductStart) + " + 12d");
  // Refused before anything is allocated: the model grid grows with 1 / resolution^2.
  const double cells = sado_model_full_cells(syn.resolution_m);
  char what[300];
  std::snprintf(what, sizeof what, ": key 'forecast.synthetic.resolution_m': a synthetic model grid of %.3g cells at %g m",
                cells, syn.resolution_m);
  s.check_memory(cells * kSadoModelBytesPerCell, s.file.string() + what,
                 "use a coarser forecast.synthetic.resolution_m");
  const auto t0 = std::chrono::steady_clock::now();
  const SadoSyntheticModel model = build_sado_model(syn.land_mask, syn.resolution_m);
  const CurvilinearGrid& grid = *model.grid;
  char buf[300];
  std::snprintf(buf, sizeof buf, "curvilinear grid %d x %d, mean spacing %.0f m, %zu water cells",
                grid.m_count(), grid.n_count(), model.mean_spacing_m,
                std::size_t(std::count_if(model.cells.kind.begin(), model.cells.kind.end(),
                                          [](CellKind k) { return k != CellKind::inactive; })));
  Log::info(buf);

  ContinuitySettings settings;
  const std::size_t times = static_cast<std::size_t>(std::floor(syn.duration_s / syn.step_s + 1e-9)) + 1;
  std::map<std::string, std::string> attributes{
      {"title", "Synthetic Delft3D-FLOW map file of the Sado estuary (tideplan)"},
      {"source", std::string("tideplan-synth-forecast ") + kVersion + " (commit " + kGitCommit +
                     "): SYNTHETIC currents, not a hydrodynamic model run"},
      {"comment",
       "The currents are synthetic: a uniform M2+S2+M4 water level and depth-averaged currents from continuity "
       "(div(T grad Phi) = 1 over wet water, h u = -d(eta)/dt T grad Phi), a river inflow and a weak along-shore "
       "tidal current; shoreline from GSHHG 2.3.7 full resolution (LGPL-3+, (c) The GMT Team). "
       "See docs/synthetic-forecast.md. Do not use for navigation."},
      {"history", format_iso8601(double(std::time(nullptr))) + " tideplan-synth-forecast --scenario " + s.name},
      {"tideplan_scenario", s.name},
      {"tideplan_river_discharge_m3s", std::to_string(settings.river_discharge_m3s)},
  };
  if (syn.layers > 1) {
    attributes["tideplan_vertical_structure"] =
        std::to_string(syn.layers) + " equal sigma layers: the depth-averaged current times (z/h)^(1/7) normalised to a "
        "layer mean of 1, plus an exchange flow of " + std::to_string(syn.exchange_speed_mps) +
        " m/s x h/(h + 5 m) x (2 z/h - 1) along the river's seaward direction (out at the surface, in at the bed)";
  }
  VerticalStructure layers;
  layers.layers = syn.layers;
  layers.exchange_speed_mps = syn.exchange_speed_mps;
  Delft3DMapWriter writer(synthetic_forecast_path(s), model.map_grid, times, kProductStart, attributes, layers);
  Progress progress("synthetic forecast");
  // Each time step is a function of the tide's level alone (the wet set and the factorisation
  // of that level), so the threads take turns over the times, each with a model of its own
  // (a factorisation is not shared); the file is written in time order after each batch.
  const int threads = std::max(1, omp_get_max_threads());
  std::vector<std::unique_ptr<SyntheticForecast>> forecasts(threads);
  std::vector<SyntheticForecastStep> batch(4 * std::size_t(threads));
  for (std::size_t first = 0; first < times; first += batch.size()) {
    const int count = static_cast<int>(std::min(batch.size(), times - first));
#pragma omp parallel for schedule(static, 1) num_threads(threads)
    for (int b = 0; b < count; ++b) {
      auto& forecast = forecasts[omp_get_thread_num()];
      if (!forecast) forecast = std::make_unique<SyntheticForecast>(grid, model.cells, sado_tide(), settings);
      forecast->step(syn.start + double(first + b) * syn.step_s, batch[b]);
    }
    for (int b = 0; b < count; ++b) writer.write_step(first + b, batch[b].time, batch[b].level_m, batch[b].flow);
    progress.update(double(first + count) / double(times));
  }
  progress.finish();
  int factorisations = 0;
  for (const auto& f : forecasts) factorisations += f ? f->factorisations() : 0;
  writer.commit();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::snprintf(buf, sizeof buf, "wrote %s: %zu times every %s from %s, %d factorisations, %.1f s",
                synthetic_forecast_path(s).c_str(), times, format_duration(syn.step_s).c_str(),
                format_iso8601(syn.start).c_str(), factorisations, seconds);
  Log::info(buf);
}

std::filesystem::path synthetic_forecast_path(const Scenario& s) { return s.artefact(kSyntheticForecastFile); }

}  // namespace tideplan
