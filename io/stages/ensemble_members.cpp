#include "io/stages/ensemble_members.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

#include "core/time_bracket.hpp"
#include "io/artefacts/artefact_names.hpp"
#include "io/readers/forecast_files.hpp"
#include "io/readers/forecast_reader.hpp"
#include "io/readers/forecast_series.hpp"

namespace tideplan {
namespace {

// A standard normal draw cut at kPerturbationCutSd, by Box-Muller on the 64-bit Mersenne
// twister, whose output the C++ standard fixes (std::normal_distribution's is not), so that
// members are the same with every compiler.
class CutNormal {
 public:
  CutNormal(std::uint64_t seed, int member) {
    std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                      static_cast<std::uint32_t>(member)};
    engine_.seed(seq);
  }
  double operator()() {
    for (;;) {
      const double u1 = uniform(), u2 = uniform();
      const double z = std::sqrt(-2 * std::log(u1)) * std::cos(2 * std::numbers::pi * u2);
      if (std::fabs(z) <= kPerturbationCutSd) return z;
    }
  }

 private:
  double uniform() { return (static_cast<double>(engine_() >> 11) + 0.5) * 0x1p-53; }  // (0, 1)
  std::mt19937_64 engine_;
};

}  // namespace

ForecastPerturbation draw_member(const EnsembleSpec& e, int member) {
  CutNormal z(e.seed, member);
  ForecastPerturbation p;
  p.phase_s = e.phase_sd_s * z();
  p.amplitude = e.amplitude_sd * z();
  p.drift_east_mps = e.drift_sd_mps * z();
  p.drift_north_mps = e.drift_sd_mps * z();
  return p;
}

ModelForecast perturbed_forecast(const ModelForecast& c, const ForecastPerturbation& p, UtcSeconds from,
                                 UtcSeconds to) {
  ModelForecast m;
  m.layout = c.layout;
  m.sources = c.sources;
  m.synthetic = c.synthetic;
  m.grid = c.grid;
  const std::size_t cells = c.grid.size(), nt = c.times.size();
  // As ForecastSeries::read_span: from the last time at or before `from` to the first at or after `to`.
  for (std::size_t k = 0; k < nt; ++k)
    if ((c.times[k] >= from || (k + 1 < nt && c.times[k + 1] > from)) && (c.times[k] <= to || (k > 0 && c.times[k - 1] < to)))
      m.times.push_back(c.times[k]);
  const bool has_level = c.state.water_level_m.size() == nt * cells;
  // The level's mean over the forecast, per cell and over the times it is wet (a dry cell's
  // level is the readers' placeholder 0): the amplitude error scales the tide, not the model's
  // reference level.
  std::vector<double> mean_level(cells, 0.0);
  if (has_level) {
    std::vector<std::size_t> wet_times(cells, 0);
    for (std::size_t k = 0; k < nt; ++k)
      for (std::size_t q = 0; q < cells; ++q)
        if (c.state.wet[k * cells + q]) mean_level[q] += c.state.water_level_m[k * cells + q], ++wet_times[q];
    for (std::size_t q = 0; q < cells; ++q) mean_level[q] = wet_times[q] ? mean_level[q] / double(wet_times[q]) : 0.0;
  }
  m.state.append_times(m.times.size(), cells);
  if (!has_level) m.state.water_level_m.clear();
  const double scale = 1 + p.amplitude;
  for (std::size_t k = 0; k < m.times.size(); ++k) {
    // The central forecast at t - phase, linear in time; held at its ends.
    const auto [k0, k1, w1] = bracket_time(c.times, m.times[k] - p.phase_s);
    const double w0 = 1 - w1;
    const std::size_t nearer = w1 >= 0.5 ? k1 : k0;  // wet or dry is not interpolated
    const std::size_t a = k0 * cells, b = k1 * cells, out = k * cells;
    for (std::size_t q = 0; q < cells; ++q) {
      const bool wet = c.state.wet[nearer * cells + q] != 0;
      m.state.wet[out + q] = wet;
      if (has_level) {
        // Between a wet and a dry time, the wet one's level (the dry one holds no level).
        const bool wet0 = c.state.wet[a + q] != 0, wet1 = c.state.wet[b + q] != 0;
        const double l0 = c.state.water_level_m[a + q], l1 = c.state.water_level_m[b + q];
        const double level = wet0 == wet1 ? w0 * l0 + w1 * l1 : wet0 ? l0 : l1;
        m.state.water_level_m[out + q] = wet0 || wet1 ? static_cast<float>(mean_level[q] + scale * (level - mean_level[q]))
                                                      : static_cast<float>(w0 * l0 + w1 * l1);
      }
      if (!wet) continue;  // no current where dry, as the readers give it
      m.state.east_mps[out + q] = static_cast<float>(
          scale * (w0 * c.state.east_mps[a + q] + w1 * c.state.east_mps[b + q]) + p.drift_east_mps);
      m.state.north_mps[out + q] = static_cast<float>(
          scale * (w0 * c.state.north_mps[a + q] + w1 * c.state.north_mps[b + q]) + p.drift_north_mps);
    }
  }
  return m;
}

std::string member_source(const Scenario& s, int member) {
  return s.ensemble.files.empty() ? s.forecast.path : s.ensemble.files.at(member - 1);
}

ModelForecast read_forecast_span(const Scenario& s, const std::string& pattern, UtcSeconds from, UtcSeconds to,
                                 double margin_s, const std::string& needed_by, std::size_t realization) {
  ForecastSpec spec = s.forecast;
  spec.realization = realization;
  std::vector<std::unique_ptr<ForecastReader>> files;
  for (const auto& path : expand_forecast_path(pattern)) files.push_back(open_forecast_file(path, spec));
  const ForecastSeries series(std::move(files));
  if (from >= series.times().front() && to <= series.times().back()) {
    from = std::max(from - margin_s, series.times().front());
    to = std::min(to + margin_s, series.times().back());
  }
  s.check_memory(double(series.times_in_span(from, to)) * double(series.grid().size()) * ModelState::kBytesPerValue,
                 pattern + ": a member's span of forecast times", "shorten window.duration or window.arrival_margin");
  ModelForecast f = series.read_span(from, to, needed_by);
  f.layout = s.forecast.layout;
  return f;
}

std::string member_label(int member, std::size_t count) {
  std::string digits = std::to_string(member);
  const std::size_t width = std::max<std::size_t>(2, std::to_string(count).size());
  return std::string(width - std::min(width, digits.size()), '0') + digits;
}

std::filesystem::path member_folder(const Scenario& s, int member) {
  return s.work_dir / artefacts::kMembers / member_label(member, s.ensemble.count());
}

}  // namespace tideplan
