world:
  bounds: {min: [0, 0], max: [10, 8]}
robot:
  start: {x: 1, y: 1, theta: 0.5, theta_deg: 30}
