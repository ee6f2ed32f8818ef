world:
  bounds: {min: [0, 0], max: [10, 8]}
  walls:
    - {points: [[5, 0], [5, 3]], material: drywal}
robot:
  start: {x: 1, y: 1}
