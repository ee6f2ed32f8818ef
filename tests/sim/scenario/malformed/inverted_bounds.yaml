world:
  bounds:
    min: [10, 0]
    max: [0, 8]
robot:
  start: {x: 1, y: 1}
