# Travel depth in the Sado estuary (docs/depth.md), on the SYNTHETIC forecast of
# scenarios/sado.yaml written in 10 sigma layers: the ebb runs fastest near the surface (a 1/7
# power-law boundary layer) and an estuarine exchange flow runs out at the surface and in at
# the bed, so that near the bed the water runs up-estuary against a weak ebb. The LAUV travels
# at 2, 6 or 12 m below the surface and dives or climbs at 0.3 m/s where that pays. The maps
# show the best depth to start at, and what choosing the depth saves against the best single
# depth held throughout and against the depth-averaged current of scenarios/sado.yaml.
forecast:
  layout: delft3d         # forecast.path left empty: the generated <work_dir>/synthetic/sado-map.nc
  current_layer: depth_average   # value.nc: the depth average, as the 2-D plan sees the current
  synthetic:
    enabled: true
    start: "2018-09-13T19:00Z"   # only what the window (and its low-water search) needs
    duration: 24h
    step: 10min
    resolution_m: 100
    land_mask: sado/land_mask_1arcsec.tif
    layers: 10
    exchange_speed_mps: 0.15

area:
  crs: "EPSG:32629"
  lon_min: -8.97          # the bay west of the mouth ...
  lon_max: -8.76          # ... and the estuary past Setubal to the eastern basin
  lat_min: 38.43
  lat_max: 38.525
  resolution_m: 100

obstacles:
  land_polygons: sado/land.geojson

vehicle:
  name: lauv-1
  speed_mps: 1.0
  min_depth_m: 2          # intertidal flats close at low water
  depths_m: [2, 6, 12]
  vertical_speed_mps: 0.3
  bottom_clearance_m: 1.0

# In the south channel off Troia: 1.4 km from land, 12.7 km by water from the mouth
# (checked on the 1 arc-second land mask; docs/synthetic-forecast.md).
target:
  lon: -8.800
  lat: 38.457
  radius_m: 100

window:
  start: low_tide
  low_tide_after: "2018-09-13T20:00Z"
  tide_station: {lon: -8.890, lat: 38.514}   # Setubal, in water off the town
  duration: 12h
  departure_step: 10min
  arrival_margin: 6h

deployment:
  candidate_area: sado/deployment_area.geojson   # where the support vessel can launch (report)
