# A small, fast variant of scenarios/sado.yaml for the test suite: a 300 m grid and a 3 h
# window on the same synthetic forecast (generated into out/sado-small).
forecast:
  layout: delft3d         # forecast.path left empty: the generated <work_dir>/synthetic/sado-map.nc
  synthetic:
    enabled: true
    start: "2018-09-13T20:00Z"
    duration: 13h           # the ingest searches 13 h after low_tide_after for the low water
    step: 10min
    resolution_m: 100
    land_mask: sado/land_mask_1arcsec.tif

area:
  crs: "EPSG:32629"
  lon_min: -8.97
  lon_max: -8.76
  lat_min: 38.43
  lat_max: 38.525
  resolution_m: 300

obstacles:
  land_polygons: sado/land.geojson

vehicle:
  name: lauv-1
  speed_mps: 1.0
  min_depth_m: 2

target:
  lon: -8.800
  lat: 38.457
  radius_m: 100

window:
  start: low_tide
  low_tide_after: "2018-09-13T20:00Z"
  tide_station: {lon: -8.890, lat: 38.514}
  duration: 3h
  departure_step: 10min
  arrival_margin: 3h
