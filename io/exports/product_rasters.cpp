#include "io/exports/product_rasters.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tideplan {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// Ends of a colour ramp: the finite range, or a symmetric one about zero.
void finite_range(const std::vector<float>& v, double& lo, double& hi, bool symmetric) {
  lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (float x : v)
    if (std::isfinite(x)) lo = std::min<double>(lo, x), hi = std::max<double>(hi, x);
  if (!(lo <= hi)) lo = 0, hi = 1;
  if (symmetric) hi = std::max(std::fabs(lo), std::fabs(hi)), lo = -hi;
  if (hi <= lo) hi = lo + 1;
}

ProductRaster single(const std::string& file, const MapsArtefact& m, std::vector<float> values,
                     const std::string& description, const std::string& units, ColourRamp ramp,
                     const RasterMetadata& extra = {}) {
  ProductRaster p;
  p.file = file;
  p.raster.grid = m.grid;
  p.raster.crs_wkt = m.crs_wkt;
  p.raster.units = units;
  p.raster.metadata = extra;
  p.raster.bands.push_back({std::move(values), description, {}});
  p.style.ramp = ramp;
  p.style.units = units;
  finite_range(p.raster.bands[0].values, p.style.min, p.style.max, ramp == ColourRamp::diverging);
  if (ramp == ColourRamp::mask) p.style.min = 0, p.style.max = 1, p.raster.overview_resampling = "NEAREST";
  return p;
}

std::vector<float> hours_since(const std::vector<double>& times, UtcSeconds origin) {
  std::vector<float> h(times.size());
  for (std::size_t p = 0; p < times.size(); ++p) h[p] = std::isfinite(times[p]) ? float((times[p] - origin) / 3600.0) : kNaN;
  return h;
}

RasterMetadata time_origin_metadata(UtcSeconds origin) {
  return {{"TIME_ORIGIN", format_iso8601(origin)}, {"TIME_UNITS", "hours since TIME_ORIGIN (UTC)"}};
}

}  // namespace

std::string file_name_part(std::string text) {
  for (char& c : text)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) c = '-';
  return text;
}

std::string file_stem(const std::string& plan, const std::string& vehicle) { return file_name_part(plan + "_" + vehicle); }

ProductRaster value_raster(const std::string& file, const ValueFunction& v, const std::string& crs_wkt) {
  ProductRaster p;
  p.file = file;
  p.raster.grid = v.grid;
  p.raster.crs_wkt = crs_wkt;
  const std::string seconds("s");  // (assigning the literal trips a GCC 12 -Wrestrict false positive)
  p.raster.units = seconds;
  char speed[32];
  std::snprintf(speed, sizeof speed, "%.3f", v.speed_mps);
  p.raster.metadata = {{"QUANTITY", "value function V(t, x): least time to the target when leaving x at t"},
                       {"SPEED_MPS", speed}};
  for (std::size_t k = 0; k < v.departures.size(); ++k) {
    RasterBand b;
    b.description = format_iso8601(v.departures[k]);
    b.metadata = {{"DEPARTURE_TIME", b.description}};
    b.values.resize(v.grid.size());
    const float* layer = v.layer(k);
    for (std::size_t q = 0; q < v.grid.size(); ++q) b.values[q] = v.reachable(layer[q]) ? layer[q] : kNaN;
    p.raster.bands.push_back(std::move(b));
  }
  p.style.ramp = ColourRamp::sequential;
  p.style.units = seconds;
  finite_range(p.raster.bands.front().values, p.style.min, p.style.max, false);
  return p;
}

std::vector<ProductRaster> map_layer_rasters(const MapsArtefact& m, UtcSeconds origin) {
  std::vector<ProductRaster> out;
  for (const MapLayer& l : m.layers) {
    if (l.raster_title.empty()) continue;
    const ColourRamp ramp = l.ramp == LayerRamp::diverging ? ColourRamp::diverging : ColourRamp::sequential;
    if (l.kind == LayerValues::utc_time)
      out.push_back(single(l.name + ".tif", m, hours_since(l.values, origin),
                           l.raster_title + ", hours since " + format_iso8601(origin), "h", ramp,
                           time_origin_metadata(origin)));
    else
      out.push_back(single(l.name + ".tif", m, std::vector<float>(l.values.begin(), l.values.end()), l.raster_title,
                           l.units, ramp));
  }
  return out;
}

std::vector<ProductRaster> rendezvous_rasters(const MapsArtefact& m, UtcSeconds origin) {
  std::vector<ProductRaster> out;
  for (const RendezvousPair& r : m.rendezvous) {
    if (!r.leader_reachable) continue;
    const std::string stem = file_stem(r.plan, r.follower);
    const RendezvousMaps& rm = r.maps;
    RasterMetadata meta = time_origin_metadata(origin);
    meta["LEADER_DEPARTURE"] = format_iso8601(rm.leader_departure);
    meta["LEADER_ARRIVAL"] = format_iso8601(rm.leader_arrival);
    meta["BAND_S"] = std::to_string(rm.band_s);
    std::vector<float> band(m.grid.size(), kNaN), tr = hours_since(rm.free_departure, origin);
    for (std::size_t p = 0; p < band.size(); ++p)
      if (std::isfinite(rm.same_departure_mismatch_s[p])) band[p] = rm.band[p] ? 1.f : 0.f;
    ProductRaster b = single(stem + "_band.tif", m, band,
                             "1 where the follower leaving with the leader arrives within the band", "1",
                             ColourRamp::mask, meta);
    b.raster.bands.push_back({rm.same_departure_mismatch_s, "arrival mismatch Vf(t1, x) - V1 (s)", {{"UNITS", "s"}}});
    out.push_back(std::move(b));
    ProductRaster f = single(stem + "_tr.tif", m, tr,
                             std::string("t_r: departure matching the leader's arrival, hours since ") + format_iso8601(origin), "h",
                             ColourRamp::sequential, meta);
    f.raster.bands.push_back({rm.free_residual_s, "residual t_r + Vf(t_r, x) - A1 (s)", {{"UNITS", "s"}}});
    out.push_back(std::move(f));
  }
  return out;
}

std::vector<ProductRaster> depth_rasters(const MapsArtefact& m) {
  if (!m.depth_by_departure) return {};
  const DepthByDeparture& d = *m.depth_by_departure;
  ProductRaster p;
  p.file = "depth_by_departure.tif";
  p.raster.grid = m.grid;
  p.raster.crs_wkt = m.crs_wkt;
  const std::string metres("m");  // (the literal trips GCC 12's -Wrestrict false positive, as above)
  p.raster.units = metres;
  p.raster.metadata = {{"QUANTITY", "travel depth to dive to when leaving at the band's departure time"}};
  const std::size_t n = m.grid.size();
  for (std::size_t k = 0; k < d.departures.size(); ++k) {
    RasterBand b;
    b.description = format_iso8601(d.departures[k]);
    b.metadata = {{"DEPARTURE_TIME", b.description}};
    b.values.assign(d.depth_m.begin() + k * n, d.depth_m.begin() + (k + 1) * n);
    p.raster.bands.push_back(std::move(b));
  }
  // Depths are classes, not a continuum: nearest for the overviews.
  p.raster.overview_resampling = "NEAREST";
  p.style.ramp = ColourRamp::sequential;
  p.style.units = metres;
  finite_range(d.depth_m, p.style.min, p.style.max, false);
  return {p};
}

}  // namespace tideplan
