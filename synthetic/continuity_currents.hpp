#pragma once
// Depth-averaged currents of a short estuary whose water level rises and falls uniformly,
// from continuity alone (docs/synthetic-forecast.md):
//   d(eta)/dt + div(q) = 0,  q = -d(eta)/dt T grad(Phi),  div(T grad Phi) = 1 on wet water,
// (T = 1 is the plain laplace(Phi) = 1 of the shared notes; T = h^(5/3) below)
// with zero flux at land and dry cells, Phi = 0 on the open sea; a river discharge routed to
// the sea the same way; and a weak along-shore tidal current outside the mouth from a
// stream function (divergence-free, zero on land). T = h^(5/3), the transport a friction-
// dominated (Manning) flow carries under a common slope, so deep channels run faster than flats.
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <cstdint>
#include <vector>

#include "core/grid/curvilinear_grid.hpp"
#include "synthetic/synthetic_estuary.hpp"

namespace tideplan {

struct ContinuitySettings {
  // Shallower cells are dry (Delft3D's DRYFLC). Dry cells take no part in continuity, so the
  // water filling the first centimetres of a flooding flat is not accounted for: keep it small.
  double dry_depth_m = 0.05;
  double river_discharge_m3s = 20;
  double alongshore_speed_mps = 0.2;  // outside the mouth at spring flood
  double alongshore_mouth_clear_m = 2500, alongshore_ramp_m = 3000;
  double alongshore_min_depth_m = 3;  // shallower corners carry no along-shore flow
  double shelf_slope = 0.004;         // the shelf's, so that the along-shore speed is uniform
};

// One time step of the staggered flow: per cell k, the u-face to (m+1, n) and v-face to (m, n+1).
struct StaggeredFlow {
  std::vector<double> u_transport_m3s, v_transport_m3s;  // along +xi / +eta
  std::vector<float> u_mps, v_mps;
  std::vector<int> u_wet, v_wet;  // KFU, KFV
  std::vector<std::uint8_t> cell_wet;
  // The seaward direction at each face, from the river's share of the flow (which runs to the
  // sea everywhere in the estuary): its face speed over the larger of the speeds of the two
  // cells it joins, in [-1, 1]; 0 outside the mouth. What the exchange flow of a layered
  // forecast follows (synthetic/vertical_structure.hpp).
  std::vector<float> u_seaward, v_seaward;
  // The water depth at each face (m), as the face speeds were computed with.
  std::vector<float> u_depth_m, v_depth_m;
};

class ContinuityCurrents {
 public:
  ContinuityCurrents(const CurvilinearGrid& grid, const EstuaryCells& cells, const ContinuitySettings& settings);
  // `alongshore_phase` in [-1, 1] scales the along-shore current (1: spring flood).
  void step(double level_m, double rate_mps, double alongshore_phase, StaggeredFlow& out);
  int factorisations() const { return factorisations_; }
  // Depth at a u/v-face for the transport-to-speed conversion: mean of the active sides.
  double u_face_depth_m(int m, int n, double level_m) const;
  double v_face_depth_m(int m, int n, double level_m) const;

 private:
  struct Face {
    std::size_t a, b;  // cells; b on the +xi/+eta side
    double geometry;  // face length / centre distance
    double length_m;
    bool u;                    // u-face of a (else v-face)
  };
  void update_wet_set(double level_m);
  void factorise(double level_m);
  double transmissivity(const Face& f, double level_m) const;
  bool open_sea(std::size_t k) const { return cells_.kind[k] == CellKind::open_sea; }

  const CurvilinearGrid& grid_;
  const EstuaryCells& cells_;
  ContinuitySettings settings_;
  std::vector<Face> faces_;
  std::vector<int> unknown_;      // cell -> row, -1 for open sea and inactive cells
  std::vector<std::size_t> river_cells_;
  struct RiverFace { std::size_t cell; bool u; bool plus_side; double length_m; };
  std::vector<RiverFace> river_faces_;
  std::vector<double> area_m2_;
  std::vector<double> psi_weight_;  // per corner (m+1/2, n+1/2), index (n+1)*(M+1)+(m+1)
  std::vector<std::uint8_t> connected_;  // wet and linked to the sea through wet faces
  Eigen::SparseMatrix<double> matrix_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver_;
  Eigen::VectorXd tide_potential_, river_potential_;  // Phi (per unit d(eta)/dt), river Psi
  bool analysed_ = false;
  int factorisations_ = 0;
};

}  // namespace tideplan
