target:
  x_m: 5000
  y_m: 5000
  radius_m: 150
window:
  start: "2018-09-14T00:00Z"
  duration: 6h
  departure_step: 10min
  arrival_margin: 6h
deployment:
  robust: p90
ensemble:
  members: 8
  seed: 42
  phase_sd: 20min
  amplitude_sd: 0.1
  wind_drift_sd_mps: 0.03
  deadline: "2018-09-14T09:30Z"
