world:
  bounds: {min: [0, 0], max: [10, 8]}
  walls:
    - polygon: [[3, 3], [6, 3]]
robot:
  start: {x: 1, y: 1}
