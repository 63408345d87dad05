sim: {clearance_resolution: 1e-9}
