uav: {radius: 0.5}
inflation: 1.0
planner: {name: bgo-rrt-connect, range: 2, attraction: 2}
