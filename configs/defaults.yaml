# tideplan scenario defaults. Every key a scenario may set is here, with its default;
# a scenario file (scenarios/NAME.yaml) only says what differs. Keys not listed here are
# errors. docs/scenario.md explains each key.

name: ""                  # defaults to the scenario file's name
work_dir: ""              # artefacts and products; default out/<name>

forecast:
  path: ""                # model output: a file or a glob of files joined along time
  layout: cf              # cf | roms | delft3d
  variables: {}           # per-quantity overrides of the layout's variable names
  current_layer: surface  # 3-D currents: surface | depth_average | a depth such as "5m"
  crs: ""                 # CRS of the model's x/y when in metres, e.g. EPSG:28992; "" = lon/lat (cf: its grid_mapping)
  synthetic:              # generate a synthetic forecast instead of reading one (sado)
    enabled: false
    start: "2018-09-10T00:00Z"
    duration: 12d
    step: 10min
    resolution_m: 100
    land_mask: ""        # land/water raster (lon/lat, 1 = land) giving the model's shoreline
    layers: 1            # sigma layers; > 1: a boundary-layer profile and an exchange flow (docs/synthetic-forecast.md)
    exchange_speed_mps: 0.15  # the exchange flow's surface outflow in a deep channel (layers > 1)

area:
  crs: auto               # "EPSG:32629", a WKT string, or auto (UTM zone of the area)
  lon_min: 0.0
  lon_max: 0.0
  lat_min: 0.0
  lat_max: 0.0
  polygon: ""             # optional OGR file bounding the area instead of the box
  resolution_m: 100

obstacles:
  model_land: true        # model land and dry cells are obstacles
  outside_model: true     # cells outside the model domain are obstacles
  land_polygons: ""       # OGR-readable coastline polygons (GeoJSON, GeoPackage, Shapefile)
  exclusion_zones: []     # further OGR files of no-go polygons

vehicle:
  name: vehicle-1
  speed_mps: 1.0
  min_depth_m: 0.0        # water shallower than this (depth + water level) is an obstacle
  depths_m: []            # two or more travel depths below the surface: the depth is a decision (docs/depth.md)
  vertical_speed_mps: 0.3 # of a dive or climb between travel depths
  bottom_clearance_m: 1.0 # a travel depth needs this much water below it
  cost:                   # what the plans minimise besides time (docs/energy.md)
    energy: false         # true: also the energy-optimal plans, the vehicle choosing its speed
    time_weight_j_per_s: 0  # what a second costs besides the battery's energy: 0 = least energy
    min_speed_mps: 0.3    # candidate speeds through the water from this to speed_mps ...
    speeds: 8             # ... this many, evenly spaced
    battery_wh: null      # the energy budget: maps show where a plan needs no more
    pareto_time_weights: []  # more time weights (J/s, ascending): the energy plan's time-energy trade-off, one solve each
  power:                  # electrical power at speed s: hotel_w + propulsion_w (s / reference_speed_mps)^exponent
    hotel_w: 15           # defaults: a light REMUS-100-class AUV, about 45 W at 1.4 m/s (docs/energy.md)
    propulsion_w: 30
    reference_speed_mps: 1.4
    exponent: 3

target:
  lon: null               # give lon/lat, or x_m/y_m in the scenario CRS
  lat: null
  x_m: null
  y_m: null
  radius_m: 100.0

window:
  start: first_forecast_time  # ISO 8601 UTC, first_forecast_time, or low_tide
  low_tide_after: null        # with start: low_tide, the first low water after this time
  tide_station:               # where the water level is read for low_tide
    lon: null
    lat: null
  duration: 12h
  departure_step: 10min
  arrival_margin: 0h          # the target may be reached this long after the last departure

solver:
  preset: default         # fast | default | accurate
  terminal: unreachable   # unreachable | hold_last
  internal_step: auto     # a duration, or auto (from max_step_length_m)
  max_step_length_m: null # overrides the preset
  approach_reach_m: 600   # flown approaches from nodes this close to the disc (docs/solver.md); 0 = none
  target_refinement: 2    # where they fly, a grid this many times as fine round the disc (docs/solver.md); 1 = none
  unreachable_value: auto # M, a duration, or auto (10 x the window and margin, >= 1 day)
  max_memory_gib: auto    # refuse grids needing more; auto = 80 % of physical memory
  threads: 0              # 0 = all cores

deployment:
  allowed_departures: []  # list of {from: ISO, to: ISO}; empty = the whole window
  isochrone_departures: [] # departure times (ISO) at which isochrones are drawn
  isochrone_step: 1h
  candidate_area: ""      # OGR polygons where deployment is possible (report); empty = all water
  robust: mean            # with an ensemble: the robust t* minimises V's mean | p90 | worst over members

rendezvous: []            # list of rendezvous plans (docs/scenario.md)

mission:                  # a multi-stage mission to the target, which is the recovery area (docs/missions.md)
  sites: []               # in visiting order: {name, lon/lat or x_m/y_m, radius_m, survey, may_wait, arrive_between}
  recovery_between: null  # [ISO, ISO]: recovery only inside this window; null = any time by the horizon
  wait_for_recovery: true # an early arrival waits at the recovery area for the window to open
  compare_greedy: true    # also plan each leg as early as possible (one more solve per leg) for the report
  launch: null            # {lon, lat} or {x_m, y_m}: plan from here; null = the best cell of deployment.candidate_area

ensemble:                 # forecast uncertainty (docs/ensembles.md); members run on MPI ranks
  members: 0              # members generated around the forecast (0 = no ensemble)
  seed: 1                 # of the generator: the same seed draws the same members
  phase_sd: 15min         # tidal phase error (normal, cut at 2.5 sd)
  amplitude_sd: 0.15      # relative error of the tide's currents and level (normal, cut at 2.5 sd)
  wind_drift_sd_mps: 0.05 # uniform wind-driven drift, each component (normal, cut at 2.5 sd)
  files: []               # instead: one member per forecast file (forecast.layout)
  realizations: false     # instead: forecast.path is a CF file with a realization dimension, members = its first `members` realizations
  deadline: null          # ISO time: also map the probability of arriving by it

export:
  figures: true
  report: true
  value_contours_after: 1h10min  # value_contours.png: V at the departure this long after the window start (the study's figure)
  value_contours_step: 1h        # ... with level curves this far apart

run:
  stage_timeout: 2h       # a stage still running after this is ended (exit 1), and nothing is published
