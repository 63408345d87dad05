# T1 - thesis 3.4, "narrow-corridor scenario": BGO-RRT vs A*, RRT, ACO over 50 runs.
# Given by the thesis: map 100 x 100, start (10, 15), goal (90, 85), extension step mu = 2,
# attractive coefficient alpha = 2, obstacles inflated by one grid cell.
# Reconstructed (the thesis prints no layout, see docs/thesis.md, decision 13): two long walls span the whole map from
# y = 35 to y = 65 and leave one corridor, 5 m wide and 30 m long, at x = 47.5..52.5, where the straight
# line from start to goal crosses the walls. Every path must go through the corridor; with the 1.5 m
# planning radius (UAV 0.5 m + inflation 1 m) its free centre band is 2 m wide. Shortest path
# about 118.4 m (visibility graph over the inflated walls), straight line 106.3 m.
bounds: [0, 0, 100, 100]
cell_size: 1
uav: {radius: 0.5}
inflation: 1.0
start: [10, 15]
goal: [90, 85]
boxes:
  - [0, 35, 47.5, 65]      # west wall
  - [52.5, 35, 100, 65]    # east wall
planner: {name: bgo-rrt, range: 2, attraction: 2}
