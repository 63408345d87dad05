# T3 - thesis 4.2: RRT, RRT-Connect, BGO-RRT, BGO-RRT-Connect over 50 runs (nodes, length, time, failures).
# Given by the thesis: map 100 m x 100 m, start (0, 0), goal (85, 30), step size u = 2,
# attractive coefficient alpha = 2, obstacles inflated by one grid cell.
# Reconstructed (the thesis prints no layout, see docs/thesis.md, decision 13): a few large walls, in the style of the
# four-rectangle world of references/ompl-fcl-moveit.md 2.5. That world's shortest path (162.5 m) is
# longer than every median the thesis reports (118.7 m for BGO-RRT-Connect), so the walls here are
# placed so that the shortest path is shorter than the thesis's best median: the path has to climb over
# a wall from the bottom edge, pass under a free-standing wall (y = 20..80), and climb over a second
# wall from the bottom edge before the goal; two more walls close the top-left and the region above the goal.
# Shortest path about 114.8 m (visibility graph over the walls inflated by the 1.5 m planning radius),
# straight line 90.1 m. The start is on the map's corner (states on the boundary are valid).
bounds: [0, 0, 100, 100]
cell_size: 1
uav: {radius: 0.5}
inflation: 1.0
start: [0, 0]
goal: [85, 30]
boxes:
  - [18, 0, 26, 32]     # wall from the bottom edge
  - [42, 20, 50, 80]    # free-standing wall
  - [62, 0, 70, 26]     # second wall from the bottom edge
  - [30, 55, 40, 100]   # wall from the top edge
  - [74, 42, 100, 48]   # shelf above the goal
planner: {name: bgo-rrt-connect, range: 2, attraction: 2}
