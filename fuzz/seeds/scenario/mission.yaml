target:
  x_m: 5000
  y_m: 5000
  radius_m: 150
window:
  start: "2018-09-14T00:00Z"
  duration: 6h
  departure_step: 10min
  arrival_margin: 6h
mission:
  launch: {x_m: 1000, y_m: 1000}
  sites:
    - {name: north, x_m: 3000, y_m: 7000, radius_m: 150, survey: 30min, may_wait: true}
    - {name: east, lon: -8.85, lat: 38.48, radius_m: 200, survey: 45min,
       arrive_between: ["2018-09-14T05:15Z", "2018-09-14T06:15Z"]}
  recovery_between: ["2018-09-14T08:00Z", "2018-09-14T10:00Z"]
  wait_for_recovery: false
  compare_greedy: true
