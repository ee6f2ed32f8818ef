# Two smart objects whose names share their first 16 bytes: both motes would reply with the same name.
world:
  bounds: {min: [0, 0], max: [10, 8]}
robot:
  start: {x: 1, y: 1}
objects:
  - {name: coffee_mug_kitchen_a, mote_id: 1, pose: {x: 4, y: 4}, size_m: [0.2, 0.2], height_m: 0.3, texture: mug}
  - {name: coffee_mug_kitchen_b, mote_id: 2, pose: {x: 6, y: 4}, size_m: [0.2, 0.2], height_m: 0.3, texture: mug}
