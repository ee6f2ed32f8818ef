world:
  bounds: {min: [0, 0], max: [10, 8]}
objects:
  - {name: mug, pose: {x: 3, y: 3}, shape: cylinder, diameter_m: 0.2, height_m: 0.3, texture: mug, texture_variant: 1001}
robot:
  start: {x: 1, y: 1}
