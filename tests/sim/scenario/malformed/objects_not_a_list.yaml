world:
  bounds: {min: [0, 0], max: [10, 8]}
objects:
  mug: {pose: {x: 3, y: 3}}
robot:
  start: {x: 1, y: 1}
