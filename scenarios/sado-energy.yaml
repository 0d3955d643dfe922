# Energy-optimal plans in the Sado estuary (docs/energy.md), on the same SYNTHETIC forecast and
# target as scenarios/sado.yaml: the LAUV may slow down (0.3 to 1.0 m/s) where the tide carries
# it, or leave when it does, to save battery. The maps show the least energy to the target at
# its best departure for energy, that departure next to the one for time, what it saves
# against the minimum-time plan at full speed, and where a 40 Wh budget suffices.
forecast:
  layout: delft3d         # forecast.path left empty: the generated <work_dir>/synthetic/sado-map.nc
  synthetic:
    enabled: true
    start: "2018-09-13T19:00Z"   # only what the window (and its low-water search) needs
    duration: 24h
    step: 10min
    resolution_m: 100
    land_mask: sado/land_mask_1arcsec.tif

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
  cost:
    energy: true
    time_weight_j_per_s: 0   # least energy
    min_speed_mps: 0.3
    speeds: 8
    battery_wh: 40
    pareto_time_weights: [5, 15, 50]   # the trade-off from the energy plan's place (report)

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
  isochrone_departures: ["2018-09-14T00:30Z"]
  candidate_area: sado/deployment_area.geojson   # where the support vessel can launch (report)
