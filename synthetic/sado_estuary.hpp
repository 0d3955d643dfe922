#pragma once
// The geography the synthetic Sado forecast is built on (docs/synthetic-forecast.md): the
// model box, the mouth between Outao and the tip of Troia, the channels with their stated
// depths, the river's entry and the Setubal tide station. Longitude/latitude in degrees
// (WGS 84); the shoreline itself comes from the GSHHG land mask, not from here.
#include <vector>

namespace tideplan {

struct GeoVertex {
  double lon_deg = 0, lat_deg = 0;
  double depth_m = 0, half_width_m = 0;  // channels only
};

struct SadoGeography {
  double lon_min = -9.00, lon_max = -8.655, lat_min = 38.37, lat_max = 38.555;
  // The mouth: from the Outao cliff east to the tip of Troia; both ends on land.
  GeoVertex mouth_north{-8.940, 38.4935}, mouth_south{-8.905, 38.4915};
  GeoVertex setubal{-8.89, 38.514};   // tide station, in water off the town
  GeoVertex river_end{-8.655, 38.406};
  std::vector<std::vector<GeoVertex>> channels;
};

SadoGeography sado_geography();

}  // namespace tideplan
