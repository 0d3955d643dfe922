#include "synthetic/sado_estuary.hpp"

namespace tideplan {

SadoGeography sado_geography() {
  SadoGeography g;
  // Depths (m below mean sea level) and Gaussian half-widths (m) along each channel axis;
  // chosen to resemble the charted estuary: a 30-40 m deep mouth, the north channel past
  // Setubal and the south channel along Troia, shallowing upstream to the river.
  g.channels = {
      // The bar channel from the bay through the mouth, deepest on the Outao side.
      {{-8.975, 38.4580, 12, 600}, {-8.955, 38.4700, 20, 450}, {-8.930, 38.4840, 30, 320},
       {-8.922, 38.4940, 34, 240}, {-8.915, 38.5005, 30, 270}},
      // North channel (Canal Norte) along the Setubal waterfront.
      {{-8.915, 38.5005, 28, 330}, {-8.897, 38.5085, 20, 300}, {-8.877, 38.5095, 15, 260},
       {-8.862, 38.5035, 12, 220}, {-8.850, 38.4960, 9, 150}, {-8.842, 38.4935, 6, 120}},
      // South channel (Canal Sul) along the inner shore of the Troia peninsula to the basin.
      {{-8.915, 38.5005, 30, 380}, {-8.896, 38.4975, 26, 330}, {-8.882, 38.4925, 22, 300},
       {-8.870, 38.4855, 20, 300}, {-8.858, 38.4770, 18, 300}, {-8.846, 38.4690, 16, 300},
       {-8.833, 38.4625, 14, 300}, {-8.815, 38.4585, 12, 300}, {-8.795, 38.4575, 11, 300},
       {-8.775, 38.4575, 10, 300}, {-8.755, 38.4570, 9, 300}, {-8.740, 38.4520, 8, 260}},
      // The Sado river channel upstream to the model's edge.
      {{-8.740, 38.4520, 8, 250}, {-8.725, 38.4410, 7, 220}, {-8.705, 38.4310, 6, 200},
       {-8.685, 38.4200, 6, 170}, {-8.655, 38.4065, 5, 150}},
      // The channel north towards Marateca.
      {{-8.755, 38.4570, 7, 220}, {-8.752, 38.4850, 6, 180}, {-8.751, 38.5100, 5, 150},
       {-8.747, 38.5300, 5, 130}, {-8.745, 38.5550, 4, 120}},
  };
  return g;
}

}  // namespace tideplan
