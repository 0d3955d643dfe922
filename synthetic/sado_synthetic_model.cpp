#include "synthetic/sado_synthetic_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/errors.hpp"
#include "io/geo/land_mask_raster.hpp"
#include "io/geo/projection.hpp"
#include "io/geo/shoreline_distance.hpp"

namespace tideplan {

namespace {

struct PlaneBox {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
};

// The model box in the plane, where its edges are curves: sampled along them.
PlaneBox plane_box(const SadoGeography& geo, const Projection& proj) {
  auto plane = [&](double lon, double lat) {
    double x, y;
    proj.to_plane(lon, lat, x, y);
    return std::complex<double>(x, y);
  };
  PlaneBox b;
  for (double f = 0; f <= 1.0; f += 0.125)
    for (const auto p : {plane(geo.lon_min + f * (geo.lon_max - geo.lon_min), geo.lat_min),
                         plane(geo.lon_min + f * (geo.lon_max - geo.lon_min), geo.lat_max),
                         plane(geo.lon_min, geo.lat_min + f * (geo.lat_max - geo.lat_min)),
                         plane(geo.lon_max, geo.lat_min + f * (geo.lat_max - geo.lat_min))}) {
      b.x0 = std::min(b.x0, p.real()), b.x1 = std::max(b.x1, p.real());
      b.y0 = std::min(b.y0, p.imag()), b.y1 = std::max(b.y1, p.imag());
    }
  return b;
}

// A computational rectangle generous enough that its bent image covers the box; cells
// outside the box are cropped away or left inactive.
ConformalGridSpec grid_spec(const PlaneBox& b, double resolution_m) {
  ConformalGridSpec spec;
  spec.centre_x_m = 0.5 * (b.x0 + b.x1);
  spec.centre_y_m = 0.5 * (b.y0 + b.y1);
  spec.width_m = 1.35 * (b.x1 - b.x0);
  spec.height_m = 1.45 * (b.y1 - b.y0);
  spec.spacing_m = resolution_m;
  spec.rotation_deg = -4;
  spec.bend = {0.12, 0.22};
  return spec;
}

}  // namespace

double sado_model_full_cells(double resolution_m) {
  const ConformalGridSpec spec = grid_spec(plane_box(sado_geography(), Projection(kSadoModelCrs)), resolution_m);
  return std::round(spec.width_m / spec.spacing_m) * std::round(spec.height_m / spec.spacing_m);
}

SadoSyntheticModel build_sado_model(const std::filesystem::path& land_mask_path, double resolution_m) {
  SadoSyntheticModel model;
  model.geography = sado_geography();
  const SadoGeography& geo = model.geography;
  const LandMaskRaster mask(land_mask_path);
  if (!mask.covers(geo.lon_min, geo.lat_min) || !mask.covers(geo.lon_max, geo.lat_max))
    throw InputError(land_mask_path.string() + ": the land mask does not cover the Sado model box (" +
                     std::to_string(geo.lon_min) + ".." + std::to_string(geo.lon_max) + " E, " +
                     std::to_string(geo.lat_min) + ".." + std::to_string(geo.lat_max) + " N)");
  const Projection proj(kSadoModelCrs);
  auto plane = [&](double lon, double lat) {
    double x, y;
    proj.to_plane(lon, lat, x, y);
    return std::complex<double>(x, y);
  };
  const PlaneBox box = plane_box(geo, proj);
  const double x0 = box.x0, x1 = box.x1, y0 = box.y0, y1 = box.y1;
  const ConformalGridSpec spec = grid_spec(box, resolution_m);
  CurvilinearGrid grid(spec);

  auto in_box = [&](double lon, double lat) {
    return lon >= geo.lon_min && lon <= geo.lon_max && lat >= geo.lat_min && lat <= geo.lat_max;
  };
  {
    int m0 = grid.m_count(), m1 = -1, n0 = grid.n_count(), n1 = -1;
    for (int n = 0; n < grid.n_count(); ++n)
      for (int m = 0; m < grid.m_count(); ++m) {
        double lon, lat;
        const auto z = grid.centre(m, n);
        proj.to_geo(z.real(), z.imag(), lon, lat);
        if (in_box(lon, lat)) m0 = std::min(m0, m), m1 = std::max(m1, m), n0 = std::min(n0, n), n1 = std::max(n1, n);
      }
    if (m1 < 0) throw std::logic_error("synthetic Sado grid misses its box");
    grid.crop(m0, m1, n0, n1);
  }
  const int M = grid.m_count(), N = grid.n_count();
  Delft3DMapGrid& mg = model.map_grid;
  mg.m = M, mg.n = N;
  const std::size_t cells = grid.size();
  mg.xz.resize(cells), mg.yz.resize(cells), mg.xcor.resize(cells), mg.ycor.resize(cells), mg.alfas_deg.resize(cells);
  std::vector<std::uint8_t> land(cells, 0), modelled(cells, 0);
  for (int n = 0; n < N; ++n)
    for (int m = 0; m < M; ++m) {
      const std::size_t k = grid.index(m, n);
      auto z = grid.centre(m, n);
      proj.to_geo(z.real(), z.imag(), mg.xz[k], mg.yz[k]);
      z = grid.corner(m, n);
      proj.to_geo(z.real(), z.imag(), mg.xcor[k], mg.ycor[k]);
      modelled[k] = in_box(mg.xz[k], mg.yz[k]);
      land[k] = mask.land_at(mg.xz[k], mg.yz[k]);
      // The grid's xi angle in the plane, plus the plane's rotation from true east (meridian
      // convergence), gives the angle from true east.
      const double a = grid.xi_angle_rad(m, n) + proj.grid_rotation_rad(mg.xz[k], mg.yz[k]);
      mg.alfas_deg[k] = a * 180 / std::numbers::pi;
    }

  EstuaryLayout layout;
  layout.mouth_a = plane(geo.mouth_north.lon_deg, geo.mouth_north.lat_deg);
  layout.mouth_b = plane(geo.mouth_south.lon_deg, geo.mouth_south.lat_deg);
  layout.inside_seed = plane(geo.setubal.lon_deg, geo.setubal.lat_deg);
  layout.river_end = plane(geo.river_end.lon_deg, geo.river_end.lat_deg);
  for (const auto& ch : geo.channels) {
    Channel c;
    for (const GeoVertex& v : ch) c.push_back({plane(v.lon_deg, v.lat_deg), v.depth_m, v.half_width_m});
    layout.channels.push_back(c);
  }
  // The distance to the real shoreline (20 m cells) shapes the flats and shelf smoothly.
  const ShorelineDistance shore(land_mask_path, kSadoModelCrs, x0 - 2000, y0 - 2000, x1 + 2000, y1 + 2000, 20);
  std::vector<double> shore_distance(cells);
  for (int n = 0; n < N; ++n)
    for (int m = 0; m < M; ++m) {
      const auto z = grid.centre(m, n);
      shore_distance[grid.index(m, n)] = shore.at(z.real(), z.imag());
    }
  model.cells = build_estuary(grid, land, modelled, layout, shore_distance);
  mg.kcs.resize(cells);
  mg.dps0_m.resize(cells);
  double spacing = 0;
  std::size_t active = 0;
  for (int n = 0; n < N; ++n)
    for (int m = 0; m < M; ++m) {
      const std::size_t k = grid.index(m, n);
      const CellKind kind = model.cells.kind[k];
      mg.kcs[k] = kind == CellKind::inactive ? 0 : kind == CellKind::water ? 1 : 2;
      mg.dps0_m[k] = model.cells.active(k) ? model.cells.bed_depth_m[k] : -5.0;
      if (model.cells.active(k)) spacing += std::sqrt(grid.cell_area_m2(m, n)), ++active;
    }
  model.mean_spacing_m = active ? spacing / double(active) : 0;
  model.grid.emplace(grid);
  return model;
}

}  // namespace tideplan
