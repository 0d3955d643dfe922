#include "planners/departure_choice.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tideplan {

DepartureChoice::DepartureChoice(std::vector<UtcSeconds> layers, const std::vector<DepartureInterval>& allowed,
                                 UtcSeconds horizon_end)
    : layers_(std::move(layers)), horizon_end_(horizon_end) {
  if (layers_.empty()) return;
  std::vector<DepartureInterval> wanted = allowed;
  if (wanted.empty()) wanted.push_back({layers_.front(), layers_.back()});
  std::sort(wanted.begin(), wanted.end());
  constexpr double tol = 1e-6;
  for (const auto& [a, b] : wanted) {
    Span s{std::max(a, layers_.front()), std::min(b, layers_.back()), 0, -1};
    if (s.from > s.to + tol) continue;
    s.first = static_cast<int>(std::lower_bound(layers_.begin(), layers_.end(), s.from - tol) - layers_.begin());
    s.last = static_cast<int>(std::upper_bound(layers_.begin(), layers_.end(), s.to + tol) - layers_.begin()) - 1;
    spans_.push_back(s);
  }
}

bool DepartureChoice::usable(const float* values, std::size_t stride, double limit_s, int k) const {
  auto value = [&](int m) { return static_cast<double>(values[static_cast<std::size_t>(m) * stride]); };
  if (!(value(k) < limit_s)) return false;
  const int K = static_cast<int>(layers_.size());
  if (k + 1 < K) return value(k + 1) < limit_s;
  if (K < 2 || !std::isfinite(horizon_end_)) return true;
  return layers_[k] + (layers_[k] - layers_[k - 1]) + value(k) <= horizon_end_;
}

void DepartureChoice::samples(const Span& s, const float* values, std::size_t stride, double limit_s,
                              std::vector<Sample>& out) const {
  out.clear();
  constexpr double tol = 1e-6;
  auto at_layer = [&](int k) { return static_cast<double>(values[static_cast<std::size_t>(k) * stride]); };
  auto between = [&](UtcSeconds t) {  // interpolated end of the span; NaN when unusable
    const int k1 = static_cast<int>(std::upper_bound(layers_.begin(), layers_.end(), t) - layers_.begin());
    const int k0 = k1 - 1;
    const double a = at_layer(k0), b = at_layer(k1);
    if (!(usable(values, stride, limit_s, k0) && usable(values, stride, limit_s, k1)))
      return std::numeric_limits<double>::quiet_NaN();
    const double w = (t - layers_[k0]) / (layers_[k1] - layers_[k0]);
    return (1 - w) * a + w * b;
  };
  const bool from_is_layer = s.first <= s.last && std::fabs(layers_[s.first] - s.from) <= tol;
  const bool to_is_layer = s.first <= s.last && std::fabs(layers_[s.last] - s.to) <= tol;
  if (!from_is_layer) {
    const double v = between(s.from);
    if (!std::isnan(v)) out.push_back({s.from, v, -1});
  }
  for (int k = s.first; k <= s.last; ++k) {
    if (usable(values, stride, limit_s, k)) out.push_back({layers_[k], at_layer(k), k});
  }
  if (!to_is_layer && s.to > s.from + tol) {
    const double v = between(s.to);
    if (!std::isnan(v)) out.push_back({s.to, v, -1});
  }
}

BestDeparture DepartureChoice::best(const float* values, std::size_t stride, double limit_s) const {
  // All usable samples, in time order within each span; the least V (the earliest of equal).
  struct Candidate {
    Sample s;
    const Span* span;
  };
  std::vector<Candidate> all;
  std::vector<Sample> ss;
  for (const Span& s : spans_) {
    samples(s, values, stride, limit_s, ss);
    for (const Sample& a : ss) all.push_back({a, &s});
  }
  if (all.empty()) return {};
  const Candidate* least = &all.front();
  for (const Candidate& c : all)
    if (c.s.v < least->s.v || (c.s.v == least->s.v && c.s.t < least->s.t)) least = &c;

  // Between layers: the vertex of the parabola through the least layer and its neighbours,
  // when both are usable layers of the same span (it lies within half a step of the layer). A
  // minimum at an interval end, or next to an unusable layer, is not refined.
  const int k = least->s.layer;
  bool refined = false;
  BestDeparture vertex{true, least->s.t, least->s.v};
  if (k > least->span->first && k < least->span->last && usable(values, stride, limit_s, k - 1) &&
      usable(values, stride, limit_s, k + 1)) {
    const double vm = values[static_cast<std::size_t>(k - 1) * stride];
    const double vp = values[static_cast<std::size_t>(k + 1) * stride];
    const double b = 0.5 * (vp - vm), c = 0.5 * (vm - 2 * least->s.v + vp);
    if (c > 0) {
      const double delta = std::clamp(-b / (2 * c), -0.5, 0.5);
      const double h = delta < 0 ? layers_[k] - layers_[k - 1] : layers_[k + 1] - layers_[k];
      vertex = {true, layers_[k] + delta * h, std::min(least->s.v, least->s.v + b * delta + c * delta * delta)};
      refined = true;
    }
  }

  // Ties. The least V is the vertex's where it lies more than the tolerance below the least
  // layer (a genuine minimum between layers), else the least sample's: a vertex fitted to
  // noise does not narrow the ties. t* is the earliest candidate (samples, and the vertex)
  // within the tolerance of it: so the vertex moves t* earlier than its layer whenever it lies
  // before it, but later only for a gain beyond the tolerance, and never past an earlier tie.
  const double least_v = least->s.v - vertex.value_s > departure_tie_tolerance_s(vertex.value_s)
                             ? vertex.value_s : least->s.v;
  const double within = least_v + departure_tie_tolerance_s(least_v);
  BestDeparture best;
  if (refined) best = vertex;
  for (const Candidate& c : all)
    if (c.s.v <= within && (!best.found || c.s.t < best.time)) best = {true, c.s.t, c.s.v};
  return best;
}

MatchedDeparture DepartureChoice::matching(const float* values, std::size_t stride, double limit_s,
                                           UtcSeconds wanted) const {
  MatchedDeparture closest;
  std::vector<Sample> ss;
  for (const Span& s : spans_) {
    samples(s, values, stride, limit_s, ss);
    for (std::size_t k = 0; k < ss.size(); ++k) {
      const double d = ss[k].t + ss[k].v - wanted;
      if (d == 0) return {true, ss[k].t, 0.0};
      // A root inside the piece to the next sample, when both are neighbouring layers (or
      // span ends) with nothing unusable between them.
      if (k + 1 < ss.size()) {
        const bool adjacent = ss[k].layer < 0 || ss[k + 1].layer < 0 || ss[k + 1].layer == ss[k].layer + 1;
        const double d1 = ss[k + 1].t + ss[k + 1].v - wanted;
        if (adjacent && d * d1 < 0) {
          const double f = d / (d - d1);
          return {true, ss[k].t + f * (ss[k + 1].t - ss[k].t), 0.0};
        }
      }
      if (!closest.found || std::fabs(d) < std::fabs(closest.residual_s)) closest = {true, ss[k].t, d};
    }
  }
  return closest;
}

}  // namespace tideplan
