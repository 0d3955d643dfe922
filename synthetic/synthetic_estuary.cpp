#include "synthetic/synthetic_estuary.hpp"

#include "core/grid/grid_flood.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>

namespace tideplan {

namespace {

double cross(std::complex<double> a, std::complex<double> b) { return a.real() * b.imag() - a.imag() * b.real(); }

// Depth a channel adds at p: the polyline's nearest point sets the axis depth and width.
double channel_depth_m(const Channel& ch, std::complex<double> p) {
  double best_d2 = std::numeric_limits<double>::infinity(), depth = -1e9;
  for (std::size_t s = 0; s + 1 < ch.size(); ++s) {
    const std::complex<double> a = ch[s].at, ab = ch[s + 1].at - a;
    const double len2 = std::norm(ab);
    const double f = len2 > 0 ? std::clamp(((p - a) * std::conj(ab)).real() / len2, 0.0, 1.0) : 0.0;
    const double d2 = std::norm(p - (a + f * ab));
    if (d2 < best_d2) {
      best_d2 = d2;
      const double w = ch[s].half_width_m + f * (ch[s + 1].half_width_m - ch[s].half_width_m);
      const double axis = ch[s].depth_m + f * (ch[s + 1].depth_m - ch[s].depth_m);
      // Cut the Gaussian at 2.5 half-widths (0.2 % of the axis depth), so that its tail does
      // not lift flats far from any channel to mean sea level.
      depth = d2 < 6.25 * w * w ? axis * std::exp(-d2 / (w * w)) : -1e9;
    }
  }
  return depth;
}

}  // namespace

bool segments_cross(std::complex<double> p, std::complex<double> q, std::complex<double> a, std::complex<double> b) {
  const double d1 = cross(q - p, a - p), d2 = cross(q - p, b - p);
  const double d3 = cross(b - a, p - a), d4 = cross(b - a, q - a);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

EstuaryCells build_estuary(const CurvilinearGrid& g, const std::vector<std::uint8_t>& land,
                           const std::vector<std::uint8_t>& modelled, const EstuaryLayout& layout,
                           const std::vector<double>& shore_distance_m) {
  const int M = g.m_count(), N = g.n_count();
  const std::size_t n_cells = g.size();
  EstuaryCells e;
  e.kind.assign(n_cells, CellKind::inactive);
  e.modelled = modelled;
  e.mouth_centre = 0.5 * (layout.mouth_a + layout.mouth_b);
  e.inside.assign(n_cells, 0);
  e.bed_depth_m.assign(n_cells, 0.0);
  for (std::size_t k = 0; k < n_cells; ++k)
    if (modelled[k] && !land[k]) e.kind[k] = CellKind::water;

  // Inside: flood fill from the seed without crossing the mouth segment.
  std::size_t seed = n_cells;
  double seed_d = std::numeric_limits<double>::infinity();
  for (int n = 0; n < N; ++n)
    for (int m = 0; m < M; ++m)
      if (e.active(g.index(m, n)))
        if (const double d = std::abs(g.centre(m, n) - layout.inside_seed); d < seed_d) seed_d = d, seed = g.index(m, n);
  if (seed == n_cells) throw std::invalid_argument("synthetic estuary: no water cell on the grid");
  e.inside[seed] = 1;
  // The mouth segment closes the estuary: the flood from inside never steps across it.
  flood_4_neighbours(M, N, e.inside, [&](std::size_t from, std::size_t to) {
    return e.active(to) && !segments_cross(g.centre(int(from % M), int(from / M)),
                                           g.centre(int(to % M), int(to / M)), layout.mouth_a, layout.mouth_b);
  });

  // Boundaries: water cells at the grid's edge or beside unmodelled cells are open sea
  // outside the mouth, the river near river_end inside, and closed walls elsewhere inside.
  const int dm[4] = {1, -1, 0, 0}, dn[4] = {0, 0, 1, -1};
  for (int n = 0; n < N; ++n)
    for (int m = 0; m < M; ++m) {
      const std::size_t k = g.index(m, n);
      if (!e.active(k)) continue;
      bool edge = false;
      for (int d = 0; d < 4; ++d) {
        const int m2 = m + dm[d], n2 = n + dn[d];
        edge |= m2 < 0 || n2 < 0 || m2 >= M || n2 >= N || !modelled[g.index(m2, n2)];
      }
      if (!edge) continue;
      if (!e.inside[k]) e.kind[k] = CellKind::open_sea;
      else if (std::abs(g.centre(m, n) - layout.river_end) < layout.river_reach_m) e.kind[k] = CellKind::river;
    }
  for (std::size_t k = 0; k < n_cells; ++k)
    if (e.inside[k] && e.kind[k] == CellKind::open_sea)
      throw std::invalid_argument("synthetic estuary: the mouth segment does not close the estuary");

  // Water the sea cannot reach on this grid (ponds, channels narrower than a cell) is land.
  {
    std::vector<std::uint8_t> reached(n_cells, 0);
    for (std::size_t k = 0; k < n_cells; ++k) reached[k] = e.kind[k] == CellKind::open_sea;
    flood_4_neighbours(M, N, reached, [&](std::size_t, std::size_t to) { return e.active(to); });
    for (std::size_t k = 0; k < n_cells; ++k)
      if (e.active(k) && !reached[k]) e.kind[k] = CellKind::inactive, e.inside[k] = 0;
  }

  // Distance by water to the nearest land centre (Dijkstra over 8 neighbours).
  e.land_distance_m.assign(n_cells, std::numeric_limits<double>::infinity());
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
  for (std::size_t k = 0; k < n_cells; ++k)
    if (modelled[k] && !e.active(k)) e.land_distance_m[k] = 0, heap.push({0.0, k});
  while (!heap.empty()) {
    const auto [d, k] = heap.top();
    heap.pop();
    if (d > e.land_distance_m[k]) continue;
    const int m = int(k % M), n = int(k / M);
    for (int a = -1; a <= 1; ++a)
      for (int b = -1; b <= 1; ++b) {
        const int m2 = m + a, n2 = n + b;
        if ((a == 0 && b == 0) || m2 < 0 || n2 < 0 || m2 >= M || n2 >= N) continue;
        const std::size_t k2 = g.index(m2, n2);
        if (!e.active(k2)) continue;
        const double d2 = d + std::abs(g.centre(m2, n2) - g.centre(m, n));
        if (d2 < e.land_distance_m[k2]) e.land_distance_m[k2] = d2, heap.push({d2, k2});
      }
  }

  for (int n = 0; n < N; ++n)
    for (int m = 0; m < M; ++m) {
      const std::size_t k = g.index(m, n);
      if (!e.active(k)) continue;
      const double by_water = std::isfinite(e.land_distance_m[k]) ? e.land_distance_m[k] : 1e5;
      const double dist = shore_distance_m.empty() ? by_water : std::min(shore_distance_m[k], by_water);
      double depth;
      if (e.inside[k])
        depth = layout.flat_shore_depth_m + (layout.bank_depth_m - layout.flat_shore_depth_m) *
                                                (1 - std::exp(-dist / layout.flat_scale_m));
      else
        depth = layout.shelf_shore_depth_m + layout.shelf_slope * dist;
      for (const Channel& ch : layout.channels) depth = std::max(depth, channel_depth_m(ch, g.centre(m, n)));
      e.bed_depth_m[k] = depth;
    }
  return e;
}

}  // namespace tideplan
