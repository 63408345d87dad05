inflation: 0.0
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
