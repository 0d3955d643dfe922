, y_m: 5000}
vehicle: {? [a]: 2}
