world:
  bounds: {min: [0, 0], max: [10, 8]}
  walls:
    - {points: [[5, 0], [5, 3]]}
    - {points: [[5, 5], [5, 9.5]]}
robot:
  start: {x: 1, y: 1}
