map: {movingai: m.map}
start: [0.5, 0.5]
goal: [3.5, 3.5]
uav: {radius: 0.1}
inflation: 0.1
