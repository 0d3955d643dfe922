#include "io/exports/raster_classes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>

namespace tideplan {
namespace {

struct Rgb {
  double r, g, b;
};

// Piecewise-linear ramps through a few stops (0..1).
Rgb along(const std::vector<std::pair<double, Rgb>>& stops, double at) {
  at = std::clamp(at, 0.0, 1.0);
  for (std::size_t k = 1; k < stops.size(); ++k)
    if (at <= stops[k].first) {
      const double f = (at - stops[k - 1].first) / (stops[k].first - stops[k - 1].first);
      const Rgb& a = stops[k - 1].second;
      const Rgb& b = stops[k].second;
      return {a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b)};
    }
  return stops.back().second;
}

std::string hex(Rgb c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", int(std::lround(c.r)), int(std::lround(c.g)), int(std::lround(c.b)));
  return buf;
}

const std::vector<std::pair<double, Rgb>> kViridis = {
    {0, {68, 1, 84}}, {0.25, {59, 82, 139}}, {0.5, {33, 145, 140}}, {0.75, {94, 201, 98}}, {1, {253, 231, 37}}};
// Blue (against the current) - white - red (with it), ColorBrewer RdBu.
const std::vector<std::pair<double, Rgb>> kDiverging = {
    {0, {33, 102, 172}}, {0.25, {103, 169, 207}}, {0.5, {247, 247, 247}}, {0.75, {239, 138, 98}}, {1, {178, 24, 43}}};

// The smallest step of `steps` that cuts [lo, hi] into at most `most` classes.
double nice_step(double lo, double hi, const std::vector<double>& steps, int most) {
  for (double s : steps)
    if (std::ceil(hi / s - 1e-9) - std::floor(lo / s + 1e-9) <= most) return s;
  return steps.back() * std::ceil((hi - lo) / (steps.back() * most));
}

std::vector<RasterClass> sequential(const std::vector<double>& bounds, const std::vector<std::string>& labels) {
  std::vector<RasterClass> out;
  const std::size_t n = labels.size();
  for (std::size_t k = 0; k < n; ++k)
    out.push_back({bounds[k + 1], labels[k], hex(along(kViridis, n > 1 ? double(k) / double(n - 1) : 0.5))});
  return out;
}

std::vector<RasterClass> durations(double lo, double hi) {
  const double step = nice_step(lo, hi, {60, 120, 300, 600, 900, 1200, 1800, 3600, 7200, 10800, 21600}, 10);
  std::vector<double> b;
  for (double x = std::floor(lo / step + 1e-9) * step; b.empty() || b.back() < hi - 1e-9; x += step) b.push_back(x);
  if (b.size() < 2) b.push_back(b.back() + step);
  std::vector<std::string> labels;
  for (std::size_t k = 0; k + 1 < b.size(); ++k) labels.push_back(duration_text(b[k]) + " – " + duration_text(b[k + 1]));
  return sequential(b, labels);
}

std::string clock_text(double utc_seconds) {
  const std::time_t t = static_cast<std::time_t>(std::llround(utc_seconds));
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[16];
  std::strftime(buf, sizeof buf, "%H:%M", &tm);
  return buf;
}

// Values are hours since the origin; the class bounds fall on round UTC clock times.
std::vector<RasterClass> clock_times(double lo_h, double hi_h, double origin) {
  const double lo = origin + lo_h * 3600, hi = origin + hi_h * 3600;
  const double step = nice_step(lo, hi, {600, 900, 1200, 1800, 3600, 7200, 10800, 21600}, 10);
  std::vector<double> b;
  for (double x = std::floor(lo / step + 1e-9) * step; b.empty() || b.back() < hi - 1e-6; x += step) b.push_back(x);
  if (b.size() < 2) b.push_back(b.back() + step);
  std::vector<std::string> labels;
  for (std::size_t k = 0; k + 1 < b.size(); ++k) labels.push_back(clock_text(b[k]) + "–" + clock_text(b[k + 1]) + " UTC");
  for (double& x : b) x = (x - origin) / 3600.0;
  return sequential(b, labels);
}

std::string percent(double g) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%+.0f", 100 * g);
  return std::string(g == 0 ? "0" : buf);
}

// The gain s / (r V) - 1 is above -100 % (the path over ground s is not negative), and up to
// max|v| / r; the classes are finer near 0, where the currents neither help nor hinder.
std::vector<RasterClass> gains(double lo, double hi) {
  lo = std::max(lo, -1.0);
  const std::vector<double> cuts = {-1, -0.5, -0.25, -0.1, 0.1, 0.25, 0.5, 1, 2, 3, 5, 10};
  std::vector<double> b{lo};
  for (double c : cuts)
    if (c > lo + 1e-9 && c < hi - 1e-9) b.push_back(c);
  b.push_back(hi);
  std::vector<RasterClass> out;
  for (std::size_t k = 0; k + 1 < b.size(); ++k) {
    const double mid = 0.5 * (b[k] + b[k + 1]);
    // White about 0; full blue at the lowest class, full red at the highest.
    const double at = mid < 0 ? 0.5 - 0.5 * std::min(1.0, -mid / std::max(-lo, 0.1))
                              : 0.5 + 0.5 * std::min(1.0, mid / std::max(hi, 0.1));
    const bool near_zero = b[k] >= -0.1 - 1e-9 && b[k + 1] <= 0.1 + 1e-9;
    out.push_back({b[k + 1], percent(b[k]) + " to " + percent(b[k + 1]) + " %" + (near_zero ? " (currents neutral)" : ""),
                   hex(near_zero ? Rgb{247, 247, 247} : along(kDiverging, at))});
  }
  return out;
}

// Any other quantity about zero (mismatches): symmetric round classes in its units.
std::vector<RasterClass> symmetric(double lo, double hi, const std::string& units) {
  const double m = std::max({std::fabs(lo), std::fabs(hi), 1e-9});
  const double step = nice_step(-m, m, {1, 2, 5, 10, 20, 50, 60, 120, 300, 600, 900, 1800, 3600}, 8);
  std::vector<RasterClass> out;
  const double top = std::ceil(m / step - 1e-9) * step;
  for (double x = -top; x < top - 1e-9; x += step) {
    const double mid = x + step / 2;
    char label[64];
    std::snprintf(label, sizeof label, "%+g to %+g %s", x, x + step, units.c_str());
    out.push_back({x + step, label, hex(along(kDiverging, 0.5 + 0.5 * mid / top))});
  }
  return out;
}

// Any other quantity: round classes in its units.
std::vector<RasterClass> linear(double lo, double hi, const std::string& units) {
  const double span = std::max(hi - lo, 1e-9);
  const double decade = std::pow(10.0, std::floor(std::log10(span / 10)));
  const double step = nice_step(lo, hi, {decade, 2 * decade, 5 * decade, 10 * decade, 20 * decade, 50 * decade}, 10);
  std::vector<double> b;
  for (double x = std::floor(lo / step + 1e-9) * step; b.empty() || b.back() < hi - 1e-9 * step; x += step) b.push_back(x);
  if (b.size() < 2) b.push_back(b.back() + step);
  std::vector<std::string> labels;
  for (std::size_t k = 0; k + 1 < b.size(); ++k) {
    char label[64];
    std::snprintf(label, sizeof label, "%g – %g %s", b[k], b[k + 1], units.c_str());
    labels.push_back(label);
  }
  return sequential(b, labels);
}

}  // namespace

std::string duration_text(double seconds) {
  const long minutes = std::lround(seconds / 60.0);
  const long h = minutes / 60, m = minutes % 60;
  char buf[32];
  if (h == 0) std::snprintf(buf, sizeof buf, "%ld min", m);
  else if (m == 0) std::snprintf(buf, sizeof buf, "%ld h", h);
  else std::snprintf(buf, sizeof buf, "%ld h %02ld", h, m);
  return buf;
}

std::vector<RasterClass> raster_classes(const RasterStyle& s) {
  if (s.ramp == ColourRamp::mask) {
    const std::string eps = s.band_s > 0 ? " ±" + duration_text(s.band_s) : "";
    return {{0, "arrives outside the band" + eps, "#000000", 0}, {1, "arrives with the leader" + eps, "#e41a1c"}};
  }
  if (s.units == "h" && std::isfinite(s.time_origin)) return clock_times(s.min, s.max, s.time_origin);
  if (s.units == "s" && s.ramp == ColourRamp::sequential) return durations(s.min, s.max);
  if (s.ramp == ColourRamp::diverging) return s.units == "1" ? gains(s.min, s.max) : symmetric(s.min, s.max, s.units);
  return linear(s.min, s.max, s.units);
}

}  // namespace tideplan
