world:
  bounds: {min: [0, 0], max: [10, 8]}
objects:
  - {name: poster, pose: {x: 3, y: 3}, size_m: [0.4, 0.05], height_m: 0.6, texture_file: ../valid/textures/label.png, texture_variant: 2}
robot:
  start: {x: 1, y: 1}
