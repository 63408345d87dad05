# T4 (thesis 4.5): EA-DWA vs DWA on a 10 m x 10 m map with four moving obstacles.
# Given by the thesis: map size, start (0,0), goal (10,8), v_max 2 m/s, w_max pi/9 rad/s,
# linear acceleration 0.2 m/s^2, angular acceleration 5 pi/18 rad/s^2, a1..a4 = 0.05, 0.05, 0.35, 0.15,
# r1 = 3 m, r2 = 2 m. The thesis gives no layout (docs/thesis.md, decision 13). Reconstruction: no static obstacles and four
# 0.6 m boxes that go back and forth across the straight line start -> goal (y = 0.8 x) at four points
# along it (x = 2.5, 5, 7, 8.5), alternating vertical and horizontal tracks, at 0.3-0.6 m/s (well below the
# UAV's 2 m/s, so that braking at 0.2 m/s^2 can still avoid them). Every track keeps clear of the start and
# goal discs. UAV radius 0.25 m (not given; a small quadrotor), sensor range 10 m: the stopping distance
# from v_max at 0.2 m/s^2 (v^2 / 2a = 10 m), so nothing the UAV could not stop for stays unseen (it was 6 m;
# measured on seeds 1-20 the change made no difference to EA-DWA's outcomes, the movers are always close).
bounds: [0, 0, 10, 10]
start: [0, 0]
goal: [10, 8]
boxes: []
inflation: 0.1
cell_size: 0.1
uav:
  radius: 0.25
  max_speed: 2.0
  max_yaw_rate: 0.3490658503988659     # pi/9
  max_accel: 0.2
  max_yaw_accel: 0.8726646259971648    # 5 pi/18
dynamic_obstacles:
  - {size: [0.6, 0.6], from: [2.5, 0.6], to: [2.5, 3.6], speed: 0.4, phase: 0.0}
  - {size: [0.6, 0.6], from: [3.5, 4.0], to: [6.5, 4.0], speed: 0.5, phase: 0.25}
  - {size: [0.6, 0.6], from: [7.0, 4.0], to: [7.0, 7.4], speed: 0.6, phase: 0.5}
  - {size: [0.6, 0.6], from: [7.4, 6.8], to: [9.4, 6.8], speed: 0.3, phase: 0.75}
local:
  a1: 0.05
  a2: 0.05
  a3: 0.35
  a4: 0.15
  r1: 3.0
  r2: 2.0
sensor:
  range: 10.0
sim:
  dt: 0.1
  goal_tolerance: 0.3
