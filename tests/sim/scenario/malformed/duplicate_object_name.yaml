world:
  bounds: {min: [0, 0], max: [10, 8]}
objects:
  - {name: crate, pose: {x: 3, y: 3}, size_m: [0.4, 0.4], height_m: 0.4, texture: wood}
  - {name: crate, pose: {x: 6, y: 3}, size_m: [0.4, 0.4], height_m: 0.4, texture: wood}
robot:
  start: {x: 1, y: 1}
