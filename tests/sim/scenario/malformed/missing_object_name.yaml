world:
  bounds: {min: [0, 0], max: [10, 8]}
objects:
  - {mote_id: 1, pose: {x: 3, y: 3}, size_m: [0.1, 0.1], height_m: 0.1, texture: book}
robot:
  start: {x: 1, y: 1}
