world:
  bounds: {min: [0, 0], max: [10, 8]}
robot:
  start: {x: 1, y: 1}
objects:
  - {name: mug, mote_id: 2, descriptor_method: surf, pose: {x: 3, y: 2}, shape: cylinder, diameter_m: 0.2, height_m: 0.2, texture: mug}
