#pragma once
// What tideplan-ensemble does for one member (docs/ensembles.md): its forecast, either a file
// of its own or the scenario's forecast with drawn errors, over the central run's window.
#include <filesystem>
#include <string>

#include "io/readers/model_forecast.hpp"
#include "io/scenario/scenario.hpp"

namespace tideplan {

// A member's errors against the central forecast.
struct ForecastPerturbation {
  double phase_s = 0;    // > 0: the tide runs late, member(t) = central(t - phase)
  double amplitude = 0;  // currents and the level's departure from its mean scaled by 1 + amplitude
  double drift_east_mps = 0, drift_north_mps = 0;  // a uniform wind-driven drift, in water
};

// Draws are cut at this many standard deviations: a member is an ordinary forecast error.
inline constexpr double kPerturbationCutSd = 2.5;

// Member `member` (1-based) of a generated ensemble: the same seed and member always draw the
// same errors, whatever the number of members or of MPI ranks.
ForecastPerturbation draw_member(const EnsembleSpec& e, int member);

// The central forecast with a member's errors, at the central forecast's times within
// [from, to]. The central forecast must cover kPerturbationCutSd phase sd beyond both ends
// (the member reads its tide that much earlier or later); where it does not, the end is held.
ModelForecast perturbed_forecast(const ModelForecast& central, const ForecastPerturbation& p, UtcSeconds from,
                                 UtcSeconds to);

// The forecast files or glob of one member: its own file, or the scenario's forecast
// (generated members, realizations).
std::string member_source(const Scenario& s, int member);
// The model forecast over [from, to] read from `pattern` (forecast.layout, its variables; of a
// CF file with a realization dimension, that realization), and `margin_s` beyond both ends as
// far as the files go. InputError when they do not cover [from, to], naming `needed_by`.
ModelForecast read_forecast_span(const Scenario& s, const std::string& pattern, UtcSeconds from, UtcSeconds to,
                                 double margin_s, const std::string& needed_by, std::size_t realization = 0);

// "01", "02", ...: as many digits as the member count needs, at least two.
std::string member_label(int member, std::size_t count);
std::filesystem::path member_folder(const Scenario& s, int member);

}  // namespace tideplan
