world:
  bounds: {min: [0, 0], max: [10, 8]}
  walls:
    - {points: [[2, 0], [2, 5]], material: concrete, thickness_m: 0.2}
robot:
  start: {x: 2.1, y: 1, theta_deg: 90}
