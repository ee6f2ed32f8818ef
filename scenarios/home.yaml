# A flat of 12 m x 9 m: living room with sofa and low tables, kitchen with counters, bedroom, hall.
#
#   y=9  +---------------------+-----------------------+
#        |   n BBBB n          |  hall                 |   W: wardrobe (1.8 m); B: bed; n: nightstands
#        | W   BBBB            .   (door x = 6,        |
#        | W   BBBB            .    y 6.4-7.6)         |
#        | W                   |                       |
#   y=5  +---  -------------------------  -------------+
#        |  (door x 2-3.2)       |g   (door x 8.5-9.7)  |   g: the kitchen's glass screen (x = 7, y 3.2-5)
#        |  TV       t           .   kitchen    KKKKK|   t: low coffee table (0.4 m), TV: TV stand (0.5 m)
#        |        SSSSSSS        .   (opening x = 7,  K|   S: sofa (0.45 m seat)
#        | R                     |    y 1.8-3.2)     K|   K: counters (0.9 m)
#   y=0  +-----------------------+--------------------+
#       x=0                    x=7                  x=12
#   R: the robot's start.
# Eight smart objects (mote ids 1-8), two wrapped in photographs, among ten dummies, two of them look-alikes
# of smart objects. Units are SI; angles in radians or *_deg.
name: home

world:
  bounds: {min: [0, 0], max: [12, 9]}
  walls:
    - {polygon: [[0, 0], [12, 0], [12, 9], [0, 9]], material: brick, thickness_m: 0.25}
    # Between the living room and kitchen (south) and the bedroom and hall (north).
    - {points: [[0, 5], [2, 5]], material: drywall}
    - {points: [[3.2, 5], [8.5, 5]], material: drywall}
    - {points: [[9.7, 5], [12, 5]], material: drywall}
    - {points: [[7, 0], [7, 1.8]], material: drywall}
    - {points: [[7, 3.2], [7, 5]], material: glass, thickness_m: 0.05}
    - {points: [[6, 5], [6, 6.4]], material: drywall}
    - {points: [[6, 7.6], [6, 9]], material: drywall}
  furniture:
    # Living room.
    - {name: sofa, pose: {x: 3.5, y: 1.55}, size_m: [2.0, 0.85], height_m: 0.45, texture: fabric}
    - {name: coffee_table, pose: {x: 3.5, y: 3.3}, size_m: [1.0, 0.6], height_m: 0.4, texture: wood}
    - {name: tv_stand, pose: {x: 0.4, y: 3.2, theta_deg: 90}, size_m: [1.6, 0.4], height_m: 0.5, texture: wood}
    - {name: side_table, pose: {x: 6.3, y: 0.5}, size_m: [0.5, 0.5], height_m: 0.55, texture: wood}
    # Kitchen: counters along the east and south walls, a table in the middle.
    - {name: counter_east, pose: {x: 11.575, y: 2.8, theta_deg: 90}, size_m: [3.0, 0.6], height_m: 0.9, texture: wood}
    - {name: counter_south, pose: {x: 9.5, y: 0.425}, size_m: [2.4, 0.6], height_m: 0.9, texture: wood}
    - {name: kitchen_table, pose: {x: 9.0, y: 3.0}, size_m: [1.0, 0.8], height_m: 0.75, texture: wood}
    # Bedroom.
    - {name: bed, pose: {x: 2.8, y: 7.6}, size_m: [1.6, 2.0], height_m: 0.5, texture: fabric}
    - {name: nightstand_west, pose: {x: 1.6, y: 8.55}, size_m: [0.45, 0.4], height_m: 0.55, texture: wood}
    - {name: nightstand_east, pose: {x: 4.0, y: 8.55}, size_m: [0.45, 0.4], height_m: 0.55, texture: wood}
    - {name: wardrobe, pose: {x: 0.425, y: 6.6, theta_deg: 90}, size_m: [1.8, 0.6], height_m: 1.8, texture: wood}
    # Hall.
    - {name: shoe_rack, pose: {x: 11.6, y: 7.0, theta_deg: 90}, size_m: [1.0, 0.35], height_m: 0.5, texture: wood}

objects:
  # Smart objects: each carries a mote.
  - {name: teapot, mote_id: 1, pose: {x: 3.3, y: 3.3}, base_z_m: 0.4, shape: cylinder, diameter_m: 0.24, height_m: 0.26, texture: teapot}
  - {name: astronaut_frame, mote_id: 2, pose: {x: 0.4, y: 2.8}, base_z_m: 0.5, shape: box, size_m: [0.05, 0.3], height_m: 0.3,
     texture_file: /usr/lib/python3/dist-packages/skimage/data/astronaut.png}
  - {name: mug, mote_id: 3, pose: {x: 11.575, y: 2.0}, base_z_m: 0.9, shape: cylinder, diameter_m: 0.22, height_m: 0.26, texture: mug}
  - {name: cereal_box, mote_id: 4, pose: {x: 9.5, y: 0.425}, base_z_m: 0.9, shape: box, size_m: [0.3, 0.1], height_m: 0.4, texture: cereal_box}
  - {name: book, mote_id: 5, pose: {x: 1.6, y: 8.55}, base_z_m: 0.55, shape: box, size_m: [0.25, 0.06], height_m: 0.32, texture: book}
  - {name: space_tin, mote_id: 6, pose: {x: 4.0, y: 8.55}, base_z_m: 0.55, shape: cylinder, diameter_m: 0.18, height_m: 0.25,
     texture_file: /usr/lib/python3/dist-packages/skimage/data/hubble_deep_field.jpg}
  - {name: toy_car, mote_id: 7, pose: {x: 4.8, y: 6.0}, shape: box, size_m: [0.3, 0.15], height_m: 0.15, texture: toy_car}
  - {name: shoe_box, mote_id: 8, pose: {x: 11.6, y: 7.0}, base_z_m: 0.5, shape: box, size_m: [0.35, 0.2], height_m: 0.2, texture: shoe_box}
  # Dummy objects: no mote. The first two are look-alikes of smart objects.
  - {name: mug_lookalike, pose: {x: 9.2, y: 3.0}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.22, height_m: 0.26, texture: mug_lookalike}
  - {name: teapot_lookalike, pose: {x: 6.3, y: 0.5}, base_z_m: 0.55, shape: cylinder, diameter_m: 0.24, height_m: 0.26, texture: teapot_lookalike}
  - {name: cushion_1, pose: {x: 2.9, y: 1.55}, base_z_m: 0.45, shape: box, size_m: [0.45, 0.45], height_m: 0.15, texture: fabric}
  - {name: cushion_2, pose: {x: 2.8, y: 7.6}, base_z_m: 0.5, shape: box, size_m: [0.5, 0.35], height_m: 0.12, texture: fabric}
  - {name: fruit_bowl, pose: {x: 8.8, y: 3.0}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.26, height_m: 0.1, texture: plain_plastic}
  - {name: bin, pose: {x: 7.5, y: 0.4}, shape: cylinder, diameter_m: 0.3, height_m: 0.4, texture: plain_plastic}
  - {name: laundry_basket, pose: {x: 5.5, y: 8.5}, shape: box, size_m: [0.5, 0.4], height_m: 0.4, texture: fabric}
  - {name: paper_stack, pose: {x: 3.8, y: 3.3}, base_z_m: 0.4, shape: box, size_m: [0.3, 0.22], height_m: 0.05, texture: paper_stack}
  - {name: carton, pose: {x: 11.5, y: 8.5}, shape: box, size_m: [0.4, 0.3], height_m: 0.3, texture: cardboard}
  - {name: umbrella_stand, pose: {x: 10.3, y: 5.5}, shape: cylinder, diameter_m: 0.25, height_m: 0.5, texture: metal}

robot:
  start: {x: 1.0, y: 0.9, theta_deg: 0}

run:
  seed: 1

# Every mission setting is the default: the robot explores by itself and visits each mote it hears.
mission:
  floor_plan: true
