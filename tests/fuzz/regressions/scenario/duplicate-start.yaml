bounds: [0, 0, 10, 10]
start: [1, 1]
start: [2, 2]
goal: [8, 8]
