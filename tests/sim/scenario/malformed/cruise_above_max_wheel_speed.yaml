world:
  bounds: {min: [0, 0], max: [10, 8]}
robot:
  start: {x: 1, y: 1}
  max_wheel_speed_mps: 0.5
route:
  waypoints: [[3, 3], [6, 3]]
  cruise_speed_mps: 0.8
