target:
  x_m: 5000
  y_m: 5000
window:
  start: low_tide
  low_tide_after: 2018-09-13T20:00Z
  tide_station: {lon: -8.89, lat: 38.52}
deployment:
  allowed_departures:
    - {from: 2018-09-13T23:00Z, to: 2018-09-14T03:00Z}
  isochrone_departures: [2018-09-14T00:00Z]
rendezvous:
  - name: same-time
    leader: {lon: -8.85, lat: 38.48, departure: 2018-09-14T00:00Z, speed_mps: 1.0}
    band: 15min
    followers:
      - {name: lauv-2, speed_mps: 1.0, departure: same, start: {x_m: 4000, y_m: 3000}}
