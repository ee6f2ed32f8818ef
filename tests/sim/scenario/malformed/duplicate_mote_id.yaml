world:
  bounds: {min: [0, 0], max: [10, 8]}
objects:
  - {name: mug, mote_id: 4, pose: {x: 3, y: 3}, shape: cylinder, diameter_m: 0.1, height_m: 0.1, texture: mug}
  - {name: vase, mote_id: 4, pose: {x: 5, y: 3}, shape: cylinder, diameter_m: 0.1, height_m: 0.3, texture: vase}
robot:
  start: {x: 1, y: 1}
