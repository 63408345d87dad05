inflation: 1.0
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
