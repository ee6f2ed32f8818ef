world:
  bounds: {min: [0, 0], max: [10, 8]}
robot:
  start: {x: 1, y: 1}
objects:
  - name: carton
    descriptor_method: sift
    pose: {x: 3, y: 2}
    size_m: [0.4, 0.3]
    height_m: 0.3
    texture: cardboard
