world:
  bounds: {min: [0, 0], max: [10, 8]}
objects:
  - name: bin
    pose: {x: 3, y: 3}
    shape: cylinder
    diameter_m: 0.3
    size_m: [0.3, 0.3]
    height_m: 0.4
    texture: plain_plastic
robot:
  start: {x: 1, y: 1}
