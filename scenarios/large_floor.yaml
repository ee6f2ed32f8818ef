# A large floor of 44 m x 24 m: four rooms along the north side, an open-plan office in the south-west, an
# open area with display stands in the middle, a glass meeting room and a brick storage room in the east.
#
#   y=24 +----------+----------b----------+----------+
#        | R1       | R2       b R3       | R4       |   b: brick wall between R2 and R3 (x = 22)
#        |          |          b          |          |
#   y=16 +---  -----+-----  ---b-----  ---+----  ----+   doors: x 5-6.2, 16-17.2, 27-28.2, 38-39.2
#        |  []    []    []     |    S    S    b storage|   []: desk islands (0.75 m) of the open plan
#        |                          C       b--  -----+   S: display stands (1.0 m), C: low cabinet
#        |  []    []    []                   |  y = 9  |   storage: x 36-44, y 9-16, door y 11-12.2
#        |                          S    S  gggggggggg|   g: the meeting room's glass walls
#        |  []    []    []               g meeting    |      (x = 34 and y = 7), door y 2.5-3.7
#        | R                             g   room     |
#   y=0  +--------------------------------------------+
#       x=0                                         x=44
#   R: the robot's start. The open plan, the middle area and the east end are one space.
# Thirty-two smart objects (mote ids 1-32): the twelve designs in three variants each (texture_variant),
# so a mug is told from another mug by its pattern; ten dummies, four of them look-alikes.
# Units are SI; angles in radians or *_deg.
name: large_floor

world:
  bounds: {min: [0, 0], max: [44, 24]}
  walls:
    - {polygon: [[0, 0], [44, 0], [44, 24], [0, 24]], material: concrete, thickness_m: 0.25}
    # The north rooms' south wall, with a door into each.
    - {points: [[0, 16], [5, 16]], material: drywall}
    - {points: [[6.2, 16], [16, 16]], material: drywall}
    - {points: [[17.2, 16], [27, 16]], material: drywall}
    - {points: [[28.2, 16], [38, 16]], material: drywall}
    - {points: [[39.2, 16], [44, 16]], material: drywall}
    - {points: [[11, 16], [11, 24]], material: drywall}
    - {points: [[22, 16], [22, 24]], material: brick, thickness_m: 0.2}
    - {points: [[33, 16], [33, 24]], material: drywall}
    # The meeting room: glass on the open side.
    - {points: [[34, 0], [34, 2.5]], material: glass, thickness_m: 0.05}
    - {points: [[34, 3.7], [34, 7], [44, 7]], material: glass, thickness_m: 0.05}
    # The storage room: brick.
    - {points: [[44, 9], [36, 9], [36, 11]], material: brick, thickness_m: 0.2}
    - {points: [[36, 12.2], [36, 16]], material: brick, thickness_m: 0.2}
  furniture:
    # Open plan: three rows of three desk islands.
    - {name: desk_w1, pose: {x: 4.0, y: 3.0}, size_m: [1.6, 0.8], height_m: 0.75, texture: wood}
    - {name: desk_c1, pose: {x: 10.0, y: 3.0}, size_m: [1.6, 0.8], height_m: 0.75, texture: wood}
    - {name: desk_e1, pose: {x: 16.0, y: 3.0}, size_m: [1.6, 0.8], height_m: 0.75, texture: wood}
    - {name: desk_w2, pose: {x: 4.0, y: 7.5}, size_m: [1.6, 0.8], height_m: 0.75, texture: wood}
    - {name: desk_c2, pose: {x: 10.0, y: 7.5}, size_m: [1.6, 0.8], height_m: 0.75, texture: wood}
    - {name: desk_e2, pose: {x: 16.0, y: 7.5}, size_m: [1.6, 0.8], height_m: 0.75, texture: wood}
    - {name: desk_w3, pose: {x: 4.0, y: 12.0}, size_m: [1.6, 0.8], height_m: 0.75, texture: wood}
    - {name: desk_c3, pose: {x: 10.0, y: 12.0}, size_m: [1.6, 0.8], height_m: 0.75, texture: wood}
    - {name: desk_e3, pose: {x: 16.0, y: 12.0}, size_m: [1.6, 0.8], height_m: 0.75, texture: wood}
    # North rooms.
    - {name: r1_desk, pose: {x: 3.0, y: 23.3}, size_m: [1.4, 0.7], height_m: 0.75, texture: wood}
    - {name: r1_cabinet, pose: {x: 10.6, y: 20.0, theta_deg: 90}, size_m: [1.2, 0.4], height_m: 0.9, texture: wood}
    - {name: r2_table, pose: {x: 16.5, y: 20.0}, size_m: [1.2, 1.2], height_m: 0.75, texture: wood}
    - {name: r2_desk, pose: {x: 20.0, y: 23.3}, size_m: [1.4, 0.7], height_m: 0.75, texture: wood}
    - {name: r3_desk_west, pose: {x: 25.0, y: 23.3}, size_m: [1.4, 0.7], height_m: 0.75, texture: wood}
    - {name: r3_desk_east, pose: {x: 31.0, y: 23.3}, size_m: [1.4, 0.7], height_m: 0.75, texture: wood}
    - {name: r3_cabinet, pose: {x: 22.35, y: 19.0, theta_deg: 90}, size_m: [1.2, 0.4], height_m: 0.9, texture: wood}
    - {name: r4_table, pose: {x: 38.0, y: 20.0}, size_m: [1.0, 1.0], height_m: 0.75, texture: wood}
    - {name: r4_cabinet, pose: {x: 43.6, y: 20.0, theta_deg: 90}, size_m: [1.2, 0.4], height_m: 0.9, texture: wood}
    # Middle area, meeting room, storage.
    - {name: stand_sw, pose: {x: 25.0, y: 4.0}, size_m: [0.5, 0.5], height_m: 1.0, texture: plain_plastic}
    - {name: stand_se, pose: {x: 30.0, y: 4.0}, size_m: [0.5, 0.5], height_m: 1.0, texture: plain_plastic}
    - {name: stand_nw, pose: {x: 25.0, y: 12.0}, size_m: [0.5, 0.5], height_m: 1.0, texture: plain_plastic}
    - {name: stand_ne, pose: {x: 30.0, y: 12.0}, size_m: [0.5, 0.5], height_m: 1.0, texture: plain_plastic}
    - {name: low_cabinet, pose: {x: 28.0, y: 8.0}, size_m: [2.0, 0.5], height_m: 0.9, texture: wood}
    - {name: meeting_table, pose: {x: 39.0, y: 3.5}, size_m: [2.4, 1.2], height_m: 0.75, texture: wood}
    - {name: storage_shelf_south, pose: {x: 40.0, y: 9.35}, size_m: [5.0, 0.5], height_m: 1.2, texture: metal}
    - {name: storage_shelf_north, pose: {x: 40.0, y: 14.5}, size_m: [5.0, 0.5], height_m: 1.2, texture: metal}

objects:
  # Smart objects: each carries a mote. Variant 0 (the default) is the design itself.
  - {name: cereal_box_a, mote_id: 1, pose: {x: 3.6, y: 3.0}, base_z_m: 0.75, shape: box, size_m: [0.1, 0.3], height_m: 0.4, texture: cereal_box}
  - {name: mug_a, mote_id: 2, pose: {x: 9.6, y: 3.0}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.22, height_m: 0.26, texture: mug}
  - {name: book_a, mote_id: 3, pose: {x: 15.6, y: 3.0}, base_z_m: 0.75, shape: box, size_m: [0.06, 0.25], height_m: 0.32, texture: book}
  - {name: teapot_a, mote_id: 4, pose: {x: 3.6, y: 7.5}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.24, height_m: 0.26, texture: teapot}
  - {name: laptop_a, mote_id: 5, pose: {x: 9.6, y: 7.5}, base_z_m: 0.75, shape: box, size_m: [0.24, 0.34], height_m: 0.22, texture: laptop}
  - {name: shoe_box_a, mote_id: 6, pose: {x: 15.6, y: 7.5}, base_z_m: 0.75, shape: box, size_m: [0.2, 0.35], height_m: 0.2, texture: shoe_box}
  - {name: vase_a, mote_id: 7, pose: {x: 3.6, y: 12.0}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.16, height_m: 0.36, texture: vase}
  - {name: plant_pot_a, mote_id: 8, pose: {x: 9.6, y: 12.0}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.3, height_m: 0.32, texture: plant_pot}
  - {name: board_game_a, mote_id: 9, pose: {x: 15.6, y: 12.0}, base_z_m: 0.75, shape: box, size_m: [0.4, 0.4], height_m: 0.1, texture: board_game}
  - {name: phone_a, mote_id: 10, pose: {x: 3.0, y: 23.3}, base_z_m: 0.75, shape: box, size_m: [0.08, 0.15], height_m: 0.25, texture: phone}
  - {name: tin_can_a, mote_id: 11, pose: {x: 10.6, y: 20.0}, base_z_m: 0.9, shape: cylinder, diameter_m: 0.12, height_m: 0.18, texture: tin_can}
  - {name: toy_car_a, mote_id: 12, pose: {x: 16.5, y: 20.0}, base_z_m: 0.75, shape: box, size_m: [0.15, 0.3], height_m: 0.15, texture: toy_car}
  - {name: cereal_box_b, mote_id: 13, pose: {x: 20.0, y: 23.3}, base_z_m: 0.75, shape: box, size_m: [0.1, 0.3], height_m: 0.4, texture: cereal_box, texture_variant: 1}
  - {name: mug_b, mote_id: 14, pose: {x: 25.0, y: 23.3}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.22, height_m: 0.26, texture: mug, texture_variant: 1}
  - {name: book_b, mote_id: 15, pose: {x: 31.0, y: 23.3}, base_z_m: 0.75, shape: box, size_m: [0.06, 0.25], height_m: 0.32, texture: book, texture_variant: 1}
  - {name: teapot_b, mote_id: 16, pose: {x: 22.35, y: 19.0}, base_z_m: 0.9, shape: cylinder, diameter_m: 0.24, height_m: 0.26, texture: teapot, texture_variant: 1}
  - {name: laptop_b, mote_id: 17, pose: {x: 38.0, y: 20.0}, base_z_m: 0.75, shape: box, size_m: [0.24, 0.34], height_m: 0.22, texture: laptop, texture_variant: 1}
  - {name: shoe_box_b, mote_id: 18, pose: {x: 43.6, y: 20.0}, base_z_m: 0.9, shape: box, size_m: [0.2, 0.35], height_m: 0.2, texture: shoe_box, texture_variant: 1}
  - {name: vase_b, mote_id: 19, pose: {x: 38.4, y: 3.5}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.16, height_m: 0.36, texture: vase, texture_variant: 1}
  - {name: plant_pot_b, mote_id: 20, pose: {x: 39.6, y: 3.5}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.3, height_m: 0.32, texture: plant_pot, texture_variant: 1}
  - {name: board_game_b, mote_id: 21, pose: {x: 40.0, y: 9.35}, base_z_m: 1.2, shape: box, size_m: [0.4, 0.4], height_m: 0.1, texture: board_game, texture_variant: 1}
  - {name: phone_b, mote_id: 22, pose: {x: 40.5, y: 14.5}, base_z_m: 1.2, shape: box, size_m: [0.08, 0.15], height_m: 0.25, texture: phone, texture_variant: 1}
  - {name: tin_can_b, mote_id: 23, pose: {x: 25.0, y: 4.0}, base_z_m: 1.0, shape: cylinder, diameter_m: 0.12, height_m: 0.18, texture: tin_can, texture_variant: 1}
  - {name: toy_car_b, mote_id: 24, pose: {x: 30.0, y: 4.0}, base_z_m: 1.0, shape: box, size_m: [0.15, 0.3], height_m: 0.15, texture: toy_car, texture_variant: 1}
  - {name: cereal_box_c, mote_id: 25, pose: {x: 25.0, y: 12.0}, base_z_m: 1.0, shape: box, size_m: [0.1, 0.3], height_m: 0.4, texture: cereal_box, texture_variant: 2}
  - {name: mug_c, mote_id: 26, pose: {x: 30.0, y: 12.0}, base_z_m: 1.0, shape: cylinder, diameter_m: 0.22, height_m: 0.26, texture: mug, texture_variant: 2}
  - {name: book_c, mote_id: 27, pose: {x: 28.0, y: 8.0}, base_z_m: 0.9, shape: box, size_m: [0.06, 0.25], height_m: 0.32, texture: book, texture_variant: 2}
  - {name: teapot_c, mote_id: 28, pose: {x: 0.6, y: 8.0}, shape: cylinder, diameter_m: 0.24, height_m: 0.26, texture: teapot, texture_variant: 2}
  - {name: laptop_c, mote_id: 29, pose: {x: 21.4, y: 0.6}, shape: box, size_m: [0.24, 0.34], height_m: 0.22, texture: laptop, texture_variant: 2}
  - {name: shoe_box_c, mote_id: 30, pose: {x: 33.4, y: 15.4}, shape: box, size_m: [0.2, 0.35], height_m: 0.2, texture: shoe_box, texture_variant: 2}
  - {name: vase_c, mote_id: 31, pose: {x: 43.4, y: 8.0}, shape: cylinder, diameter_m: 0.16, height_m: 0.36, texture: vase, texture_variant: 2}
  - {name: plant_pot_c, mote_id: 32, pose: {x: 13.0, y: 17.0}, shape: cylinder, diameter_m: 0.3, height_m: 0.32, texture: plant_pot, texture_variant: 2}
  # Dummy objects: no mote. The first four are look-alikes of smart objects.
  - {name: mug_lookalike, pose: {x: 10.4, y: 3.0}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.22, height_m: 0.26, texture: mug_lookalike}
  - {name: book_lookalike, pose: {x: 31.4, y: 23.3}, base_z_m: 0.75, shape: box, size_m: [0.06, 0.25], height_m: 0.32, texture: book_lookalike}
  - {name: vase_lookalike, pose: {x: 4.4, y: 12.0}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.16, height_m: 0.36, texture: vase_lookalike}
  - {name: laptop_lookalike, pose: {x: 16.4, y: 7.5}, base_z_m: 0.75, shape: box, size_m: [0.24, 0.34], height_m: 0.22, texture: laptop_lookalike}
  - {name: carton_1, pose: {x: 0.6, y: 15.3}, shape: box, size_m: [0.4, 0.3], height_m: 0.3, texture: cardboard}
  - {name: carton_2, pose: {x: 42.0, y: 12.0}, shape: box, size_m: [0.45, 0.35], height_m: 0.35, texture: cardboard}
  - {name: carton_3, pose: {x: 38.5, y: 9.35}, base_z_m: 1.2, shape: box, size_m: [0.4, 0.3], height_m: 0.3, texture: cardboard}
  - {name: bin_1, pose: {x: 21.5, y: 15.4}, shape: cylinder, diameter_m: 0.3, height_m: 0.4, texture: plain_plastic}
  - {name: bin_2, pose: {x: 32.5, y: 17.0}, shape: cylinder, diameter_m: 0.3, height_m: 0.4, texture: plain_plastic}
  - {name: paper_stack, pose: {x: 4.4, y: 3.0}, base_z_m: 0.75, shape: box, size_m: [0.3, 0.22], height_m: 0.12, texture: paper_stack}

robot:
  start: {x: 1.0, y: 1.0, theta_deg: 0}

run:
  seed: 1

# Every mission setting is the default: the robot explores the floor by itself and visits each mote it hears.
mission:
  floor_plan: true
