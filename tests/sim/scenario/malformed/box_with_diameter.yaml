world:
  bounds: {min: [0, 0], max: [10, 8]}
objects:
  - name: carton
    pose: {x: 3, y: 3}
    shape: box
    size_m: [0.3, 0.3]
    diameter_m: 0.3
    height_m: 0.4
    texture: cardboard
robot:
  start: {x: 1, y: 1}
