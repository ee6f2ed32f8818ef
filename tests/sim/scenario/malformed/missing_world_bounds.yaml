world:
  walls:
    - {points: [[1, 0], [1, 5]]}
robot:
  start: {x: 3, y: 1}
