inflation: 0.1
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
