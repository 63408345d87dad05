dynamic_obstacles:
  - {size: [1, 1], from: [5, 12], to: [5, 16], speed: 1e300}
