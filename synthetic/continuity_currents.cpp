#include "synthetic/continuity_currents.hpp"

#include "core/grid/grid_flood.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tideplan {

namespace {
// Faces touching a dry cell keep a vanishing conductance instead of leaving the matrix, so
// the sparsity pattern (and its symbolic analysis) never changes as flats dry and flood.
constexpr double kClosedFaceFactor = 1e-9;
}  // namespace

ContinuityCurrents::ContinuityCurrents(const CurvilinearGrid& grid, const EstuaryCells& cells,
                                       const ContinuitySettings& settings)
    : grid_(grid), cells_(cells), settings_(settings) {
  const int M = grid.m_count(), N = grid.n_count();
  const std::size_t n_cells = grid.size();
  unknown_.assign(n_cells, -1);
  area_m2_.assign(n_cells, 0.0);
  int rows = 0;
  for (int n = 0; n < N; ++n)
    for (int m = 0; m < M; ++m) {
      const std::size_t k = grid.index(m, n);
      if (!cells.active(k)) continue;
      area_m2_[k] = grid.cell_area_m2(m, n);
      if (!open_sea(k)) unknown_[k] = rows++;
      if (cells.kind[k] == CellKind::river) river_cells_.push_back(k);
    }
  for (int n = 0; n < N; ++n)
    for (int m = 0; m < M; ++m) {
      const std::size_t k = grid.index(m, n);
      if (!cells.active(k)) continue;
      if (m + 1 < M && cells.active(grid.index(m + 1, n))) {
        const std::size_t b = grid.index(m + 1, n);
        const double length = grid.u_face_length_m(m, n);
        faces_.push_back({k, b, length / grid.u_centre_distance_m(m, n), length, true});
      }
      if (n + 1 < N && cells.active(grid.index(m, n + 1))) {
        const std::size_t b = grid.index(m, n + 1);
        const double length = grid.v_face_length_m(m, n);
        faces_.push_back({k, b, length / grid.v_centre_distance_m(m, n), length, false});
      }
    }
  // The river enters each river cell through a face on the model's outer edge.
  for (std::size_t k : river_cells_) {
    const int m = int(k % M), n = int(k / M);
    auto outside = [&](int m2, int n2) {
      return m2 >= M || n2 >= N || (m2 >= 0 && n2 >= 0 && !cells.modelled[grid.index(m2, n2)]);
    };
    if (outside(m + 1, n)) river_faces_.push_back({k, true, true, grid.u_face_length_m(m, n)});
    else if (outside(m, n + 1)) river_faces_.push_back({k, false, true, grid.v_face_length_m(m, n)});
    else if (m > 0 && outside(m - 1, n)) river_faces_.push_back({k, true, false, grid.u_face_length_m(m - 1, n)});
    else if (n > 0 && outside(m, n - 1)) river_faces_.push_back({k, false, false, grid.v_face_length_m(m, n - 1)});
  }
  // Along-shore stream function weights at corners: zero at land, inside and near the mouth.
  psi_weight_.assign(std::size_t(M + 1) * (N + 1), 0.0);
  const std::complex<double> mouth = cells.mouth_centre;
  for (int n = -1; n < N; ++n)
    for (int m = -1; m < M; ++m) {
      double h = 1e9;
      bool any = false, blocked = false;
      for (int a = 0; a <= 1; ++a)
        for (int b = 0; b <= 1; ++b) {
          const int m2 = m + a, n2 = n + b;
          if (m2 < 0 || n2 < 0 || m2 >= M || n2 >= N) continue;
          const std::size_t k = grid.index(m2, n2);
          if (!cells.modelled[k]) continue;
          if (!cells.active(k) || cells.inside[k]) blocked = true;
          else any = true, h = std::min(h, cells.bed_depth_m[k]);
        }
      if (!any || blocked) continue;
      const double excess = std::max(h - settings.alongshore_min_depth_m, 0.0);
      const double r = (std::abs(grid.corner(m, n) - mouth) - settings.alongshore_mouth_clear_m) / settings.alongshore_ramp_m;
      const double x = std::clamp(r, 0.0, 1.0), taper = x * x * (3 - 2 * x);
      psi_weight_[std::size_t(n + 1) * (M + 1) + (m + 1)] = taper * excess * excess / (2 * settings.shelf_slope);
    }
  connected_.assign(n_cells, 0);
  tide_potential_ = Eigen::VectorXd::Zero(rows);
  river_potential_ = Eigen::VectorXd::Zero(rows);
}

void ContinuityCurrents::update_wet_set(double level_m) {
  const std::size_t n_cells = grid_.size();
  std::vector<std::uint8_t> wet(n_cells, 0), linked(n_cells, 0);
  for (std::size_t k = 0; k < n_cells; ++k)
    wet[k] = cells_.active(k) && cells_.bed_depth_m[k] + level_m > settings_.dry_depth_m;
  // Wet cells cut off from the sea by dry flats hold their water: they take no part.
  for (std::size_t k = 0; k < n_cells; ++k)
    if (wet[k] && open_sea(k)) linked[k] = 1;
  flood_4_neighbours(grid_.m_count(), grid_.n_count(), linked, [&](std::size_t, std::size_t to) { return wet[to] != 0; });
  connected_ = std::move(linked);
}

double ContinuityCurrents::transmissivity(const Face& f, double level_m) const {
  // Friction-dominated flow under a common surface slope carries q ~ h^(5/3) (Manning), so
  // channels take more of the transport and shallow flats move slowly.
  const double h = std::max(0.5 * (cells_.bed_depth_m[f.a] + cells_.bed_depth_m[f.b]) + level_m, settings_.dry_depth_m);
  return std::pow(h, 5.0 / 3.0);
}

void ContinuityCurrents::factorise(double level_m) {
  const int rows = static_cast<int>(tide_potential_.size());
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(faces_.size() * 4);
  for (const Face& f : faces_) {
    const double g = f.geometry * transmissivity(f, level_m) * (connected_[f.a] && connected_[f.b] ? 1.0 : kClosedFaceFactor);
    const int ra = unknown_[f.a], rb = unknown_[f.b];
    if (ra >= 0) t.emplace_back(ra, ra, g);
    if (rb >= 0) t.emplace_back(rb, rb, g);
    if (ra >= 0 && rb >= 0) t.emplace_back(ra, rb, -g), t.emplace_back(rb, ra, -g);
  }
  matrix_.resize(rows, rows);
  matrix_.setFromTriplets(t.begin(), t.end());
  if (!analysed_) solver_.analyzePattern(matrix_), analysed_ = true;
  solver_.factorize(matrix_);
  if (solver_.info() != Eigen::Success) throw std::runtime_error("continuity currents: factorisation failed");
  ++factorisations_;
  Eigen::VectorXd tide_rhs = Eigen::VectorXd::Zero(rows), river_rhs = Eigen::VectorXd::Zero(rows);
  for (std::size_t k = 0; k < unknown_.size(); ++k)
    if (unknown_[k] >= 0 && connected_[k]) tide_rhs[unknown_[k]] = -area_m2_[k];
  std::size_t fed = 0;
  for (const RiverFace& r : river_faces_) fed += connected_[r.cell];
  for (const RiverFace& r : river_faces_)
    if (connected_[r.cell]) river_rhs[unknown_[r.cell]] += settings_.river_discharge_m3s / double(fed);
  tide_potential_ = solver_.solve(tide_rhs);
  river_potential_ = solver_.solve(river_rhs);
}

double ContinuityCurrents::u_face_depth_m(int m, int n, double level_m) const {
  const int M = grid_.m_count();
  const std::size_t a = grid_.index(m, n);
  const bool b_ok = m + 1 < M && cells_.active(grid_.index(m + 1, n));
  const double bed = b_ok ? 0.5 * (cells_.bed_depth_m[a] + cells_.bed_depth_m[grid_.index(m + 1, n)]) : cells_.bed_depth_m[a];
  return std::max(bed + level_m, settings_.dry_depth_m);
}

double ContinuityCurrents::v_face_depth_m(int m, int n, double level_m) const {
  const int N = grid_.n_count();
  const std::size_t a = grid_.index(m, n);
  const bool b_ok = n + 1 < N && cells_.active(grid_.index(m, n + 1));
  const double bed = b_ok ? 0.5 * (cells_.bed_depth_m[a] + cells_.bed_depth_m[grid_.index(m, n + 1)]) : cells_.bed_depth_m[a];
  return std::max(bed + level_m, settings_.dry_depth_m);
}

void ContinuityCurrents::step(double level_m, double rate_mps, double alongshore_phase, StaggeredFlow& out) {
  update_wet_set(level_m);
  factorise(level_m);
  const int M = grid_.m_count();
  const std::size_t n_cells = grid_.size();
  out.u_transport_m3s.assign(n_cells, 0.0);
  out.v_transport_m3s.assign(n_cells, 0.0);
  out.u_mps.assign(n_cells, 0.0f);
  out.v_mps.assign(n_cells, 0.0f);
  out.u_wet.assign(n_cells, 0);
  out.v_wet.assign(n_cells, 0);
  out.cell_wet = connected_;
  out.u_seaward.assign(n_cells, 0.0f);
  out.v_seaward.assign(n_cells, 0.0f);
  out.u_depth_m.assign(n_cells, 0.0f);
  out.v_depth_m.assign(n_cells, 0.0f);
  std::vector<double> river_u(n_cells, 0.0), river_v(n_cells, 0.0);  // the river's face speeds
  auto potential = [&](const Eigen::VectorXd& p, std::size_t k) { return unknown_[k] >= 0 ? p[unknown_[k]] : 0.0; };
  auto psi = [&](int m, int n) { return psi_weight_[std::size_t(n + 1) * (M + 1) + (m + 1)]; };
  const double stream_scale = alongshore_phase * settings_.alongshore_speed_mps;
  for (const Face& f : faces_) {
    if (!(connected_[f.a] && connected_[f.b])) continue;
    const int m = int(f.a % M), n = int(f.a / M);
    const double dphi = potential(tide_potential_, f.b) - potential(tide_potential_, f.a);
    const double dpsi = potential(river_potential_, f.b) - potential(river_potential_, f.a);
    // Stream function across the face: +xi flux = psi(+eta end) - psi(-eta end), and so on.
    const double stream = f.u ? psi(m, n) - psi(m, n - 1) : psi(m - 1, n) - psi(m, n);
    const double q = -f.geometry * transmissivity(f, level_m) * (rate_mps * dphi + dpsi) + stream_scale * stream;
    const double river = -f.geometry * transmissivity(f, level_m) * dpsi;
    if (f.u) {
      const double h = u_face_depth_m(m, n, level_m);
      out.u_transport_m3s[f.a] = q;
      out.u_mps[f.a] = static_cast<float>(q / (h * f.length_m));
      out.u_wet[f.a] = 1;
      out.u_depth_m[f.a] = static_cast<float>(h);
      river_u[f.a] = river / (h * f.length_m);
    } else {
      const double h = v_face_depth_m(m, n, level_m);
      out.v_transport_m3s[f.a] = q;
      out.v_mps[f.a] = static_cast<float>(q / (h * f.length_m));
      out.v_wet[f.a] = 1;
      out.v_depth_m[f.a] = static_cast<float>(h);
      river_v[f.a] = river / (h * f.length_m);
    }
  }
  // The river's speed at each cell from its four faces, and each face's seaward share of it.
  std::vector<double> river_speed(n_cells, 0.0);
  for (std::size_t k = 0; k < n_cells; ++k) {
    const int m = int(k % M), n = int(k / M);
    const double u = 0.5 * (river_u[k] + (m > 0 ? river_u[k - 1] : 0.0));
    const double v = 0.5 * (river_v[k] + (n > 0 ? river_v[k - M] : 0.0));
    river_speed[k] = std::hypot(u, v);
  }
  for (const Face& f : faces_) {
    if (!(connected_[f.a] && connected_[f.b]) || !(cells_.inside[f.a] && cells_.inside[f.b])) continue;
    const double scale = std::max(river_speed[f.a], river_speed[f.b]);
    if (!(scale > 0)) continue;
    const double share = std::clamp((f.u ? river_u : river_v)[f.a] / scale, -1.0, 1.0);
    (f.u ? out.u_seaward : out.v_seaward)[f.a] = static_cast<float>(share);
  }
  std::size_t fed = 0;
  for (const RiverFace& r : river_faces_) fed += connected_[r.cell];
  for (const RiverFace& r : river_faces_) {
    if (!connected_[r.cell]) continue;
    const int m = int(r.cell % M), n = int(r.cell / M);
    // Inflow runs towards the cell: against the axis on its + side, along it on its - side.
    const double q = (r.plus_side ? -1.0 : 1.0) * settings_.river_discharge_m3s / double(fed);
    const std::size_t face = r.plus_side ? r.cell : (r.u ? grid_.index(m - 1, n) : grid_.index(m, n - 1));
    const double h = std::max(cells_.bed_depth_m[r.cell] + level_m, settings_.dry_depth_m);
    (r.u ? out.u_transport_m3s : out.v_transport_m3s)[face] = q;
    (r.u ? out.u_mps : out.v_mps)[face] = static_cast<float>(q / (h * r.length_m));
    (r.u ? out.u_wet : out.v_wet)[face] = 1;
  }
  (void)n_cells;
}

}  // namespace tideplan
