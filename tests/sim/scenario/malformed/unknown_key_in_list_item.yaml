world:
  bounds: {min: [0, 0], max: [10, 8]}
  walls:
    - {points: [[5, 0], [5, 3]], material: brick}
    - {points: [[5, 5], [5, 8]], materail: brick}
robot:
  start: {x: 1, y: 1}
