#include "io/scenario/ensemble_spec.hpp"

namespace tideplan {

// More members than this is a typo for a seed or a count of something else; a nightly
// service with more splits them over scenarios.
constexpr int kMaxMembers = 1000;

void read_ensemble(const ScenarioFile& f, Scenario& s) {
  EnsembleSpec& e = s.ensemble;
  e.members = f.integer("ensemble.members");
  if (e.members < 0 || e.members > kMaxMembers)
    f.fail("ensemble.members", "a count of members from 0 to " + std::to_string(kMaxMembers));
  e.seed = static_cast<std::uint64_t>(f.integer("ensemble.seed"));
  e.phase_sd_s = f.duration_s("ensemble.phase_sd");
  if (e.phase_sd_s > 3 * 3600.0) f.fail("ensemble.phase_sd", "a tidal phase error of at most 3h");
  e.amplitude_sd = f.non_negative("ensemble.amplitude_sd");
  if (e.amplitude_sd > 0.3) f.fail("ensemble.amplitude_sd", "a relative amplitude error of at most 0.3");
  e.drift_sd_mps = f.non_negative("ensemble.wind_drift_sd_mps");
  if (e.drift_sd_mps > 1) f.fail("ensemble.wind_drift_sd_mps", "a drift of at most 1 m/s");
  for (std::size_t k = 0; k < f.list_size("ensemble.files"); ++k)
    e.files.push_back(f.file_path("ensemble.files[" + std::to_string(k) + "]").string());
  if (!e.files.empty() && e.members > 0)
    f.fail("ensemble.members", "0 when ensemble.files names the members (one member per file)");
  if (static_cast<int>(e.files.size()) > kMaxMembers)
    f.fail("ensemble.files", "at most " + std::to_string(kMaxMembers) + " member files");
  e.realizations = f.flag("ensemble.realizations");
  if (e.realizations && !e.files.empty()) f.fail("ensemble.realizations", "false when ensemble.files names the members");
  if (e.realizations && s.forecast.layout != "cf")
    f.fail("ensemble.realizations", "forecast.layout cf (a CF file with a realization dimension), not " + s.forecast.layout);
  if (e.realizations && e.members < 1)
    f.fail("ensemble.members", "the number of the file's realizations to use (at least 1) with ensemble.realizations");
  if (!f.is_null("ensemble.deadline")) e.deadline = f.time("ensemble.deadline");
  const std::string robust = f.choice("deployment.robust", {"mean", "p90", "worst"});
  s.deployment.robust = robust == "p90"     ? MemberStatistic::p90
                        : robust == "worst" ? MemberStatistic::worst
                                            : MemberStatistic::mean;
}

}  // namespace tideplan
