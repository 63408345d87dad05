bounds: [0, 0, 1e308, 1e308]
start: [1, 1]
goal: [2, 2]
