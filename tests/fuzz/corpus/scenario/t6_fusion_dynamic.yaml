# T6 (thesis 4.6): T5 plus two 5 m x 5 m obstacles going back and forth at 2 m/s on
# (27.5,22.5)-(27.5,12.5) and (57.5,72.5)-(67.5,72.5) (thesis numbers). Everything below the
# dynamic_obstacles block is T5 unchanged; phases are varied by the run seed (sim.randomize_phase).
# Given by the thesis: 100 m x 100 m, start (0,0), goal (50,90), v_max 6 m/s, w_max pi/4 rad/s,
# a1..a4 = 0.05, 0.05, 0.35, 0.15, r1 = 5 m, r2 = 2 m. Not given (docs/thesis.md, decision 13): the layout, the accelerations,
# the UAV size. Reconstruction: the layout is chosen so that the planned paths pass where T6's two movers
# go back and forth (T6 = this file + the movers):
#  - a wall along the bottom [8, 0]-[45, 7] and a large block [0, 28]-[55, 80] leave an east-west corridor
#    y in [7, 28], so every path from (0,0) turns around (8, 7) and crosses x = 27.5 at y ~ 13-22, inside
#    the vertical track of T6's first mover ((27.5, 12.5)-(27.5, 22.5), box 5 x 5);
#  - a block [72, 28]-[100, 100] leaves a north-south corridor x in [55, 72] to the goal, which the paths
#    climb at x ~ 56-62, crossing y = 72.5 inside the horizontal track of the second mover
#    ((57.5, 72.5)-(67.5, 72.5));
#  - a pillar [61, 45]-[66, 52] in that corridor makes the local planner work.
# The shortest path is about 129 m (the thesis's EA-DWA path: 128.4 m). Accelerations 1 m/s^2 and
# 5 pi/18 rad/s^2 (T4's yaw acceleration; a multirotor-scale linear acceleration, since 0.2 m/s^2 would
# need 30 s to reach 6 m/s), UAV radius 0.5 m, sensor range 20 m.
# (Kept at 1 m/s^2: with the EA-DWA fixes of 2026-12, T6 EA-DWA on seeds 1-20 measured 10/20 successes at
# 1 m/s^2, 9/20 at 2 m/s^2 and 5/20 at 3 m/s^2.)
bounds: [0, 0, 100, 100]
start: [0, 0]
goal: [50, 90]
boxes:
  - [8, 0, 45, 7]
  - [0, 28, 55, 80]
  - [72, 28, 100, 100]
  - [61, 45, 66, 52]
inflation: 1.0
cell_size: 1.0
uav:
  radius: 0.5
  max_speed: 6.0
  max_yaw_rate: 0.7853981633974483     # pi/4
  max_accel: 1.0
  max_yaw_accel: 0.8726646259971648    # 5 pi/18
local:
  a1: 0.05
  a2: 0.05
  a3: 0.35
  a4: 0.15
  r1: 5.0
  r2: 2.0
  reach_radius: 3.0
  # A key point missed by less than this, once passed, is not circled back to: the tightest turn at v_max is
  # v_max / w_max = 7.6 m in radius. Shared by dwa and ea-dwa (measured, seeds 1-10 of T5: dwa 2/10 -> 10/10,
  # ea-dwa 10/10 either way, 169.7 m -> 139.2 m flown).
  pass_radius: 10.0
  keypoint_safety: 2.0
sensor:
  range: 20.0
sim:
  dt: 0.1
  goal_tolerance: 1.0
dynamic_obstacles:
  - {size: [5, 5], from: [27.5, 22.5], to: [27.5, 12.5], speed: 2.0, phase: 0.0}
  - {size: [5, 5], from: [57.5, 72.5], to: [67.5, 72.5], speed: 2.0, phase: 0.0}
