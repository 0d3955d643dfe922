target: {x_m: 5000, y_m: 5000}
window:
  start: 2018-02-31T00:00Z
