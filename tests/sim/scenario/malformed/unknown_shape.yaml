world:
  bounds: {min: [0, 0], max: [10, 8]}
objects:
  - {name: ball, pose: {x: 3, y: 3}, shape: sphere, diameter_m: 0.2, height_m: 0.2, texture: plain_plastic}
robot:
  start: {x: 1, y: 1}
