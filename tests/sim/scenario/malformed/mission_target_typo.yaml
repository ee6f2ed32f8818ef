world:
  bounds: {min: [0, 0], max: [10, 8]}
objects:
  - {name: mug, mote_id: 1, pose: {x: 3, y: 3}, shape: cylinder, diameter_m: 0.2, height_m: 0.25, texture: mug}
robot:
  start: {x: 1, y: 1}
mission:
  targets: [mugg]
