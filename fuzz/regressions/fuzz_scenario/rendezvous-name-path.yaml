target: {x_m: 5000, y_m: 5000}
rendezvous:
  - name: ../../../tmp/outside
    leader: {x_m: 0, y_m: 0, departure: 2018-09-13T23:30Z}
