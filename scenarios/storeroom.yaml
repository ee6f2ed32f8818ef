# A dim storeroom of 14 m x 10 m: two blocks of four rows of shelving (0.9-1.8 m high) with 1.2 m aisles
# between the rows, a cross aisle between the blocks, and a small glass-fronted office in the north-west corner.
#
#   y=10 +---------+------------------------------------+
#        | office  |                              P     |   P: a pallet with cartons
#   y=7.5+gg    ---+                                    |
#        |              =====    ============           |   =: shelf rows at y = 7.1, 5.4, 3.7, 2
#        |         ============  ============           |      (west block x 2-6, its north row x 4.5-6;
#        |         ============  ============           |      east block x 8-12)
#        |         ============  ============           |
#        | R                                            |
#   y=0  +----------------------------------------------+
#       x=0                                           x=14
#   R: the robot's start. The office's door: x 2-3.2 in its south wall (y = 7.5), its front west of it glass.
#   The light is a fifth of an office's (world.lighting): the camera needs longer exposures and more gain.
# Eight smart objects (mote ids 1-8) on shelves and on the floor, among ten dummies, two of them look-alikes
# of smart objects. Units are SI; angles in radians or *_deg.
name: storeroom

world:
  bounds: {min: [0, 0], max: [14, 10]}
  walls:
    - {polygon: [[0, 0], [14, 0], [14, 10], [0, 10]], material: concrete, thickness_m: 0.25}
    - {points: [[0, 7.5], [2, 7.5]], material: glass, thickness_m: 0.05}
    - {points: [[3.2, 7.5], [3.5, 7.5], [3.5, 10]], material: brick, thickness_m: 0.2}
  lighting:
    ambient: 0.3
    brightness: 0.2
  furniture:
    # Rows of shelving, 4 m x 0.5 m, their heights mixed so the camera meets every height.
    - {name: shelf_w1, pose: {x: 4.0, y: 2.0}, size_m: [4.0, 0.5], height_m: 0.9, texture: metal}
    - {name: shelf_w2, pose: {x: 4.0, y: 3.7}, size_m: [4.0, 0.5], height_m: 1.2, texture: metal}
    - {name: shelf_w3, pose: {x: 4.0, y: 5.4}, size_m: [4.0, 0.5], height_m: 1.8, texture: metal}
    - {name: shelf_w4, pose: {x: 5.25, y: 7.1}, size_m: [1.5, 0.5], height_m: 0.9, texture: metal}
    - {name: shelf_e1, pose: {x: 10.0, y: 2.0}, size_m: [4.0, 0.5], height_m: 1.5, texture: metal}
    - {name: shelf_e2, pose: {x: 10.0, y: 3.7}, size_m: [4.0, 0.5], height_m: 0.9, texture: metal}
    - {name: shelf_e3, pose: {x: 10.0, y: 5.4}, size_m: [4.0, 0.5], height_m: 1.2, texture: metal}
    - {name: shelf_e4, pose: {x: 10.0, y: 7.1}, size_m: [4.0, 0.5], height_m: 1.8, texture: metal}
    - {name: office_desk, pose: {x: 1.0, y: 9.4}, size_m: [1.4, 0.7], height_m: 0.75, texture: wood}
    - {name: pallet, pose: {x: 12.8, y: 9.0}, size_m: [1.2, 1.0], height_m: 0.15, texture: wood}

objects:
  # Smart objects: each carries a mote.
  - {name: shoe_box, mote_id: 1, pose: {x: 3.0, y: 2.0}, base_z_m: 0.9, shape: box, size_m: [0.35, 0.2], height_m: 0.2, texture: shoe_box}
  - {name: cereal_box, mote_id: 2, pose: {x: 5.0, y: 3.7}, base_z_m: 1.2, shape: box, size_m: [0.3, 0.1], height_m: 0.4, texture: cereal_box}
  - {name: board_game, mote_id: 3, pose: {x: 4.0, y: 5.4}, base_z_m: 1.8, shape: box, size_m: [0.4, 0.4], height_m: 0.1, texture: board_game}
  - {name: tin_can, mote_id: 4, pose: {x: 9.0, y: 2.0}, base_z_m: 1.5, shape: cylinder, diameter_m: 0.12, height_m: 0.18, texture: tin_can}
  - {name: toy_car, mote_id: 5, pose: {x: 11.0, y: 3.7}, base_z_m: 0.9, shape: box, size_m: [0.3, 0.15], height_m: 0.15, texture: toy_car}
  - {name: plant_pot, mote_id: 6, pose: {x: 13.4, y: 4.5}, shape: cylinder, diameter_m: 0.3, height_m: 0.32, texture: plant_pot}
  - {name: laptop, mote_id: 7, pose: {x: 1.2, y: 9.4, theta_deg: 90}, base_z_m: 0.75, shape: box, size_m: [0.24, 0.34], height_m: 0.22, texture: laptop}
  - {name: shoe_box_2, mote_id: 8, pose: {x: 7.0, y: 0.5}, shape: box, size_m: [0.35, 0.2], height_m: 0.2, texture: shoe_box, texture_variant: 1}
  # Dummy objects: no mote. The first two are look-alikes of smart objects.
  - {name: shoe_box_lookalike, pose: {x: 11.0, y: 5.4}, base_z_m: 1.2, shape: box, size_m: [0.35, 0.2], height_m: 0.2, texture: shoe_box_lookalike}
  - {name: cereal_box_lookalike, pose: {x: 5.5, y: 7.1}, base_z_m: 0.9, shape: box, size_m: [0.3, 0.1], height_m: 0.4, texture: cereal_box_lookalike}
  - {name: carton_1, pose: {x: 3.0, y: 3.7}, base_z_m: 1.2, shape: box, size_m: [0.4, 0.3], height_m: 0.3, texture: cardboard}
  - {name: carton_2, pose: {x: 5.0, y: 2.0}, base_z_m: 0.9, shape: box, size_m: [0.45, 0.35], height_m: 0.35, texture: cardboard}
  - {name: carton_3, pose: {x: 9.5, y: 3.7}, base_z_m: 0.9, shape: box, size_m: [0.4, 0.3], height_m: 0.3, texture: cardboard}
  - {name: carton_4, pose: {x: 12.5, y: 9.0}, base_z_m: 0.15, shape: box, size_m: [0.5, 0.4], height_m: 0.4, texture: cardboard}
  - {name: carton_5, pose: {x: 13.1, y: 9.0}, base_z_m: 0.15, shape: box, size_m: [0.4, 0.4], height_m: 0.3, texture: cardboard}
  - {name: crate_1, pose: {x: 0.6, y: 4.5}, shape: box, size_m: [0.5, 0.5], height_m: 0.5, texture: wood}
  - {name: crate_2, pose: {x: 11.0, y: 7.1}, base_z_m: 1.8, shape: box, size_m: [0.4, 0.4], height_m: 0.4, texture: wood}
  - {name: metal_box, pose: {x: 9.0, y: 5.4}, base_z_m: 1.2, shape: box, size_m: [0.3, 0.3], height_m: 0.3, texture: metal}

robot:
  start: {x: 1.0, y: 1.0, theta_deg: 0}

run:
  seed: 1

# Every mission setting is the default: the robot explores by itself and visits each mote it hears.
mission:
  floor_plan: true
