target: {x_m: 5000, y_m: 5000}
vehicle: {? [a]: 1}
