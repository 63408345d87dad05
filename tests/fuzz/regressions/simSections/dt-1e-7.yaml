sim: {dt: 1e-7}
