# A multi-stage mission in the Sado estuary (docs/missions.md), on the same SYNTHETIC forecast
# as scenarios/sado.yaml: launched from the support vessel in the bay west of the mouth, the
# LAUV surveys a site in the north channel off Setubal for 30 min, then one in the south
# channel off Troia for 45 min, starting at high-water slack, and is recovered at the Setubal
# waterfront inside a two-hour window. The solve plans the whole mission as one value function
# (stages solved last to first) and, for the report, the same mission flown leg by leg as
# early as possible: that one arrives in the south channel too early whenever nothing holds
# it back, and cannot hold station in the channel's current to wait for the slack.
forecast:
  layout: delft3d
  synthetic:
    enabled: true
    start: "2018-09-13T19:00Z"
    duration: 24h
    step: 10min
    resolution_m: 100
    land_mask: sado/land_mask_1arcsec.tif

area:
  crs: "EPSG:32629"
  lon_min: -8.97
  lon_max: -8.76
  lat_min: 38.43
  lat_max: 38.525
  resolution_m: 100

obstacles:
  land_polygons: sado/land.geojson

vehicle:
  name: lauv-1
  speed_mps: 1.0
  min_depth_m: 2

# The recovery area: the Setubal waterfront, in water off the town at every tide.
target:
  lon: -8.885
  lat: 38.511
  radius_m: 150

window:
  start: low_tide
  low_tide_after: "2018-09-13T20:00Z"
  tide_station: {lon: -8.890, lat: 38.514}
  duration: 12h
  departure_step: 10min
  arrival_margin: 6h

deployment:
  candidate_area: sado/deployment_area.geojson   # the launch: the best cell of the bay west of the mouth

mission:
  sites:
    - name: north-channel      # off Setubal, east of the town
      lon: -8.860
      lat: 38.500
      radius_m: 150
      survey: 30min
      may_wait: true           # may wait on site for a better tide before surveying
    - name: south-channel      # off Troia, where scenarios/sado.yaml has its target
      lon: -8.815
      lat: 38.462
      radius_m: 150
      survey: 45min
      arrive_between: ["2018-09-14T05:15Z", "2018-09-14T06:15Z"]   # around high water at Setubal (05:15)
      may_wait: false          # cannot hold station in the channel: the survey starts on arrival
  recovery_between: ["2018-09-14T08:00Z", "2018-09-14T10:00Z"]
  wait_for_recovery: true
  compare_greedy: true
