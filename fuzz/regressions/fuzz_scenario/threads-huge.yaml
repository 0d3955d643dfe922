target: {x_m: 5000, y_m: 5000}
solver:
  threads: 100000000
