# Mote ids are 16-bit and 0xFFFF is the broadcast address.
world:
  bounds: {min: [0, 0], max: [10, 8]}
objects:
  - name: mug
    mote_id: 70000
    pose: {x: 3, y: 3}
    shape: cylinder
    diameter_m: 0.1
    height_m: 0.1
    texture: mug
robot:
  start: {x: 1, y: 1}
