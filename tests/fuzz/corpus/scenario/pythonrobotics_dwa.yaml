# Replica of the PythonRobotics DWA demo (AtsushiSakai/PythonRobotics,
# PathPlanning/DynamicWindowApproach/dynamic_window_approach.py, main(), circle robot):
# start (0, 0) heading pi/8, goal (10, 10) reached within
# 1 m, the demo's 15 point obstacles as 0.02 m boxes, robot radius 1 m, max speed 1 m/s, accel 0.2 m/s^2,
# yaw rate 40 deg/s, yaw accel 40 deg/s^2, dt 0.1 s, horizon 3 s.
# Differences from the peer, by design: our velocities are v in [0, v_max] (the peer allows reverse down to
# -0.5 m/s), the samples are a 20 x 21 grid over the one-period ("classic") window, plus w = 0 (the peer:
# 0.01 m/s x 0.1 deg/s arange, about 400 at the start), the critics are normalised and maximised (Fox et al.)
# with the peer's weights (to_goal 0.15, obstacle 1.0, speed 1.0 as a1, a2, a3; the thesis's 0.05/0.05/0.35
# let the velocity term dominate and the UAV brakes into point (9, 11) after missing the goal), no
# anti-stuck rule, and the simulator flies exact arcs (the peer: semi-implicit Euler).
# clearance_cap 1 m (one robot radius): the Dist term saturates beyond it, as the peer's 1/min_r flattens;
# the default cap r1 = 3 m (a thesis T4 number, not the peer's) made Dist dominate in this cluttered demo and
# doubled the path (measured: 39.4 m / 649 deg with 3 m, 16.2 m / 163 deg with 1 m; the peer 19.43 m / 253.6 deg).
# Run it with `--global none` (the peer has no global planner): the goal is the only key point.
bounds: [-3, -3, 16, 16]
start: [0, 0, 0.39269908169872414]      # heading pi/8
goal: [10, 10]
inflation: 0.0
cell_size: 0.1
boxes:
  - [-1.01, -1.01, -0.99, -0.99]   # point (-1, -1)
  - [-0.01, 1.99, 0.01, 2.01]   # point (0, 2)
  - [3.99, 1.99, 4.01, 2.01]   # point (4, 2)
  - [4.99, 3.99, 5.01, 4.01]   # point (5, 4)
  - [4.99, 4.99, 5.01, 5.01]   # point (5, 5)
  - [4.99, 5.99, 5.01, 6.01]   # point (5, 6)
  - [4.99, 8.99, 5.01, 9.01]   # point (5, 9)
  - [7.99, 8.99, 8.01, 9.01]   # point (8, 9)
  - [6.99, 8.99, 7.01, 9.01]   # point (7, 9)
  - [7.99, 9.99, 8.01, 10.01]   # point (8, 10)
  - [8.99, 10.99, 9.01, 11.01]   # point (9, 11)
  - [11.99, 12.99, 12.01, 13.01]   # point (12, 13)
  - [11.99, 11.99, 12.01, 12.01]   # point (12, 12)
  - [14.99, 14.99, 15.01, 15.01]   # point (15, 15)
  - [12.99, 12.99, 13.01, 13.01]   # point (13, 13)
uav:
  radius: 1.0
  max_speed: 1.0
  max_yaw_rate: 0.6981317007977318     # 40 deg/s
  max_accel: 0.2
  max_yaw_accel: 0.6981317007977318    # 40 deg/s^2
local:
  preset: dwa
  window: period
  a1: 0.15
  a2: 1.0
  a3: 1.0
  clearance_cap: 1.0
  horizon: 3.0
  sub_step: 0.1
  v_samples: 20
  w_samples: 21
  reach_radius: 1.0
sensor:
  range: 5.0
sim:
  dt: 0.1
  goal_tolerance: 1.0
  time_limit: 120
  clearance_resolution: 0.02
