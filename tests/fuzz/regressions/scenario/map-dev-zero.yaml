map: {movingai: /dev/zero}
start: [1, 1]
goal: [2, 2]
