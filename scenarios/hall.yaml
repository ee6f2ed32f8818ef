# An open exhibition hall of 16 m x 12 m: few walls, the objects on tables and display stands.
#
#   y=12 +-----------+------------------------------------+
#        | S3        |b                 S2      T4        |   b: a brick alcove wall (x = 5, y 9-12)
#        |    T2     |b                                   |
#        |           |                                    |
#        |                       T3                       |
#        |                                 g              |   g: a glass screen (x = 11, y 0-4.5)
#        |                                 g     T5       |      closing the hall's south-east corner
#        |    T1          S1               g              |      on its west side only
#        | R                               g              |
#   y=0  +-----------------------------------------------+
#       x=0                                             x=16
#   R: the robot's start. T: tables (0.75 m), S: display stands (1.0 m).
# Eight smart objects (mote ids 1-8), two of them wrapped in photographs, and eight dummies, two of them
# look-alikes of smart objects. Units are SI; angles in radians or *_deg.
name: hall

world:
  bounds: {min: [0, 0], max: [16, 12]}
  walls:
    - {polygon: [[0, 0], [16, 0], [16, 12], [0, 12]], material: concrete, thickness_m: 0.2}
    - {points: [[5, 12], [5, 9]], material: brick, thickness_m: 0.2}
    - {points: [[11, 0], [11, 4.5]], material: glass, thickness_m: 0.05}
  furniture:
    - {name: table_1, pose: {x: 3.0, y: 3.0}, size_m: [1.2, 0.8], height_m: 0.75, texture: wood}
    - {name: table_2, pose: {x: 2.5, y: 8.5}, size_m: [1.2, 0.8], height_m: 0.75, texture: wood}
    - {name: table_3, pose: {x: 8.0, y: 6.5}, size_m: [1.6, 0.8], height_m: 0.75, texture: wood}
    - {name: table_4, pose: {x: 13.5, y: 9.5}, size_m: [1.2, 0.8], height_m: 0.75, texture: wood}
    - {name: table_5, pose: {x: 13.5, y: 2.5}, size_m: [1.2, 0.8], height_m: 0.75, texture: wood}
    - {name: stand_1, pose: {x: 6.5, y: 2.0}, size_m: [0.5, 0.5], height_m: 1.0, texture: plain_plastic}
    - {name: stand_2, pose: {x: 10.0, y: 10.0}, size_m: [0.5, 0.5], height_m: 1.0, texture: plain_plastic}
    - {name: stand_3, pose: {x: 1.0, y: 11.0}, size_m: [0.5, 0.5], height_m: 1.0, texture: plain_plastic}

objects:
  # Smart objects: each carries a mote.
  - {name: cereal_box, mote_id: 1, pose: {x: 0.5, y: 5.5}, shape: box, size_m: [0.1, 0.3], height_m: 0.4, texture: cereal_box}
  - {name: mug, mote_id: 2, pose: {x: 3.2, y: 3.0}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.22, height_m: 0.26, texture: mug}
  - {name: coffee_box, mote_id: 3, pose: {x: 2.5, y: 8.5, theta_deg: 90}, base_z_m: 0.75, shape: box, size_m: [0.3, 0.2], height_m: 0.25,
     texture_file: /usr/lib/python3/dist-packages/skimage/data/coffee.png}
  - {name: vase, mote_id: 4, pose: {x: 6.5, y: 2.0}, base_z_m: 1.0, shape: cylinder, diameter_m: 0.16, height_m: 0.36, texture: vase}
  - {name: teapot, mote_id: 5, pose: {x: 7.6, y: 6.5}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.24, height_m: 0.26, texture: teapot}
  - {name: cat_tin, mote_id: 6, pose: {x: 10.0, y: 10.0}, base_z_m: 1.0, shape: cylinder, diameter_m: 0.2, height_m: 0.3,
     texture_file: /usr/lib/python3/dist-packages/skimage/data/chelsea.png}
  - {name: toy_car, mote_id: 7, pose: {x: 13.5, y: 2.5}, base_z_m: 0.75, shape: box, size_m: [0.3, 0.15], height_m: 0.15, texture: toy_car}
  - {name: board_game, mote_id: 8, pose: {x: 15.4, y: 11.3}, shape: box, size_m: [0.4, 0.4], height_m: 0.1, texture: board_game}
  # Dummy objects: no mote. The first two are look-alikes of smart objects.
  - {name: mug_lookalike, pose: {x: 13.5, y: 9.5}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.22, height_m: 0.26, texture: mug_lookalike}
  - {name: vase_lookalike, pose: {x: 1.0, y: 11.0}, base_z_m: 1.0, shape: cylinder, diameter_m: 0.16, height_m: 0.36, texture: vase_lookalike}
  - {name: carton_1, pose: {x: 8.5, y: 0.5}, shape: box, size_m: [0.4, 0.3], height_m: 0.3, texture: cardboard}
  - {name: carton_2, pose: {x: 15.4, y: 6.0}, shape: box, size_m: [0.45, 0.35], height_m: 0.35, texture: cardboard}
  - {name: bin_1, pose: {x: 4.6, y: 11.5}, shape: cylinder, diameter_m: 0.3, height_m: 0.4, texture: plain_plastic}
  - {name: bin_2, pose: {x: 11.5, y: 0.5}, shape: cylinder, diameter_m: 0.3, height_m: 0.4, texture: plain_plastic}
  - {name: paper_stack, pose: {x: 8.5, y: 6.6}, base_z_m: 0.75, shape: box, size_m: [0.3, 0.22], height_m: 0.12, texture: paper_stack}
  - {name: crate, pose: {x: 6.0, y: 9.5}, shape: box, size_m: [0.4, 0.4], height_m: 0.4, texture: wood}

robot:
  start: {x: 0.8, y: 0.8, theta_deg: 45}

run:
  seed: 1

# Every mission setting is the default: the robot explores the hall by itself and visits each mote it hears.
mission:
  floor_plan: true
