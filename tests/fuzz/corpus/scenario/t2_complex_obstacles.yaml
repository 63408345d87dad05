# T2 - thesis 3.4, "complex obstacle scenario": BGO-RRT vs A*, RRT, ACO over 50 runs.
# Given by the thesis: map 50 x 50, start (0, 0), goal (45, 20), extension step mu = 1,
# attractive coefficient alpha = 1, obstacles inflated by one grid cell.
# Reconstructed (the thesis prints no layout, see docs/thesis.md, decision 13): 22 hand-placed boxes of mixed size
# (2 x 12 walls, 9 x 2 bars, 3 x 3 blocks) spread over the whole map so that the straight line is blocked
# several times and many routes of different homotopy exist; passages are 1 to 6 m wide after inflation.
# The goal sits in a pocket open to the north-west and south. The start is on the corner (states on the
# boundary are valid); the nearest box is 5 m away. Shortest path about 64.2 m (visibility graph over
# the boxes inflated by the 1.5 m planning radius), straight line 49.2 m.
bounds: [0, 0, 50, 50]
cell_size: 1
uav: {radius: 0.5}
inflation: 1.0
start: [0, 0]
goal: [45, 20]
boxes:
  - [4, 3, 7, 11]       # tall block right of the start
  - [11, 0, 14, 4]      # block on the bottom edge
  - [10, 8, 19, 10]     # bar
  - [17, 3, 21, 6]      # block
  - [24, 6, 26, 18]     # thin wall
  - [28, 0, 34, 3]      # low block on the bottom edge
  - [29, 9, 35, 13]     # block
  - [36, 14, 39, 26]    # wall west of the goal
  - [41, 5, 46, 10]     # block south of the goal
  - [44, 26, 50, 28]    # bar north of the goal
  - [2, 17, 11, 20]     # bar, upper left
  - [15, 15, 19, 24]    # block
  - [20, 27, 28, 30]    # bar
  - [30, 18, 34, 22]    # block
  - [6, 28, 10, 36]     # block
  - [14, 38, 22, 41]    # bar
  - [29, 33, 36, 38]    # block
  - [40, 32, 43, 41]    # wall
  - [25, 43, 31, 48]    # block at the top
  - [45, 34, 49, 37]    # block, top right
  - [0, 42, 5, 45]      # block on the left edge
  - [36, 44, 44, 46]    # bar, top right
planner: {name: bgo-rrt, range: 1, attraction: 1}
