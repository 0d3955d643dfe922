#include "planners/rendezvous.hpp"

#include <cmath>
#include <limits>

namespace tideplan {

std::optional<double> leader_time_to_target(const ValueSampler& leader, const RendezvousLeader& l) {
  return leader.value(l.departure, l.x_m, l.y_m);
}

RendezvousMaps rendezvous_maps(const ValueSampler& follower, const DepartureChoice& choice,
                               UtcSeconds t1, UtcSeconds a1, double band_s) {
  const ValueFunction& vf = follower.value_function();
  const std::size_t n = vf.grid.size();
  const float fnan = std::numeric_limits<float>::quiet_NaN();
  RendezvousMaps m;
  m.leader_departure = t1;
  m.leader_arrival = a1;
  m.band_s = band_s;
  m.same_departure_mismatch_s.assign(n, fnan);
  m.band.assign(n, 0);
  m.free_departure.assign(n, std::numeric_limits<double>::quiet_NaN());
  m.free_residual_s.assign(n, fnan);
  m.free_feasible.assign(n, 0);
  const double limit = 0.5 * vf.unreachable_s;
#pragma omp parallel for schedule(static)
  for (std::size_t p = 0; p < n; ++p) {
    if (const auto v = follower.node_value(t1, p)) {
      const double d = t1 + *v - a1;
      m.same_departure_mismatch_s[p] = static_cast<float>(d);
      m.band[p] = std::fabs(d) <= band_s;
    }
    const MatchedDeparture md = choice.matching(&vf.seconds[p], n, limit, a1);
    if (md.found) {
      m.free_departure[p] = md.time;
      m.free_residual_s[p] = static_cast<float>(md.residual_s);
      m.free_feasible[p] = std::fabs(md.residual_s) <= band_s;
    }
  }
  return m;
}

MatchedDeparture rendezvous_departure_at(const ValueSampler& follower, const DepartureChoice& choice,
                                         double x, double y, UtcSeconds a1) {
  const ValueFunction& vf = follower.value_function();
  std::vector<float> series(vf.departures.size());
  for (std::size_t k = 0; k < series.size(); ++k) {
    const auto v = follower.value(vf.departures[k], x, y);
    series[k] = v ? static_cast<float>(*v) : static_cast<float>(vf.unreachable_s);
  }
  return choice.matching(series.data(), 1, 0.5 * vf.unreachable_s, a1);
}

}  // namespace tideplan
