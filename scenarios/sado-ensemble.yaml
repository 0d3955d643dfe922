# The Sado scenario (scenarios/sado.yaml) under forecast uncertainty: 16 members generated
# around the synthetic forecast with tidal phase errors of 15 min, amplitude errors of 15 % and
# a wind-driven drift of 5 cm/s (standard deviations; docs/ensembles.md). The robust
# deployment time minimises the 90th percentile of the time to target over the members.
# `make scenario=sado-ensemble MPI_RANKS=2` runs the members on two MPI ranks.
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

# A rendezvous (docs/planners.md): its odds over the members are in the report. The window starts at the low water of about
# 2018-09-13T23:27Z, so the leader leaves inside it.
deployment:
  robust: p90             # the robust t* minimises the 90th-percentile member's time to target
  isochrone_departures: ["2018-09-14T00:30Z", "2018-09-14T03:00Z"]
  candidate_area: sado/deployment_area.geojson   # where the support vessel can launch (report)

rendezvous:
  # Same departure time: a second LAUV leaves with the leader from the bay north-west of it;
  # the band shows every start from which it arrives within 15 min of the leader.
  - name: same-time
    leader: {lon: -8.930, lat: 38.470, departure: "2018-09-14T00:30Z"}
    band: 15min
    followers:
      - {name: lauv-2, departure: same, start: {lon: -8.945, lat: 38.483}}

ensemble:
  members: 16
  seed: 20180913
  phase_sd: 15min
  amplitude_sd: 0.15
  wind_drift_sd_mps: 0.05
  deadline: "2018-09-14T08:00Z"   # the support vessel leaves the recovery area then
