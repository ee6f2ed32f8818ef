# A corridor of 24 m x 2 m with five offices off it, one door each (1.2 m wide).
#
#   y=10 +-------------+-------------+-------------+
#        | N1          | N2 (glass   b N3          |   b: brick wall between N2 and N3
#        |             |  front)     b             |
#   y=6  +----  -------+ggg  ggggggg+------  -----+   g: N2's glass front on the corridor
#        | R        corridor                       |
#   y=4  +-------  ----------------------  -------+
#        | S1                 | S2                 |
#        |                    |                    |
#   y=0  +--------------------+--------------------+
#       x=0                 x=12                 x=24
#   R: the robot's start, at the corridor's west end. Doors: N1 x 3.4-4.6, N2 x 11.4-12.6, N3 x 19.4-20.6,
#   S1 x 5.4-6.6, S2 x 17.4-18.6.
# Eight smart objects (mote ids 1-8), one wrapped in a photograph, among nine dummies, two of them look-alikes
# of smart objects. Units are SI; angles in radians or *_deg.
name: corridor

world:
  bounds: {min: [0, 0], max: [24, 10]}
  walls:
    - {polygon: [[0, 0], [24, 0], [24, 10], [0, 10]], material: concrete, thickness_m: 0.2}
    # The corridor's north side, N2's front of glass.
    - {points: [[0, 6], [3.4, 6]], material: drywall}
    - {points: [[4.6, 6], [8, 6]], material: drywall}
    - {points: [[8, 6], [11.4, 6]], material: glass, thickness_m: 0.05}
    - {points: [[12.6, 6], [16, 6]], material: glass, thickness_m: 0.05}
    - {points: [[16, 6], [19.4, 6]], material: drywall}
    - {points: [[20.6, 6], [24, 6]], material: drywall}
    # Its south side.
    - {points: [[0, 4], [5.4, 4]], material: drywall}
    - {points: [[6.6, 4], [17.4, 4]], material: drywall}
    - {points: [[18.6, 4], [24, 4]], material: drywall}
    # Between the offices.
    - {points: [[8, 6], [8, 10]], material: drywall}
    - {points: [[16, 6], [16, 10]], material: brick, thickness_m: 0.2}
    - {points: [[12, 0], [12, 4]], material: drywall}
  furniture:
    - {name: n1_desk, pose: {x: 2.0, y: 9.4}, size_m: [1.4, 0.7], height_m: 0.75, texture: wood}
    - {name: n1_cabinet, pose: {x: 7.7, y: 8.0, theta_deg: 90}, size_m: [1.2, 0.4], height_m: 0.9, texture: wood}
    - {name: n2_desk, pose: {x: 12.0, y: 9.4}, size_m: [1.4, 0.7], height_m: 0.75, texture: wood}
    - {name: n2_table, pose: {x: 14.5, y: 7.8}, size_m: [0.8, 0.8], height_m: 0.75, texture: wood}
    - {name: n3_desk, pose: {x: 20.0, y: 9.4}, size_m: [1.4, 0.7], height_m: 0.75, texture: wood}
    - {name: n3_cabinet, pose: {x: 23.7, y: 7.8, theta_deg: 90}, size_m: [1.2, 0.4], height_m: 0.9, texture: wood}
    - {name: s1_desk_west, pose: {x: 3.0, y: 0.6}, size_m: [1.4, 0.7], height_m: 0.75, texture: wood}
    - {name: s1_desk_east, pose: {x: 9.0, y: 0.6}, size_m: [1.4, 0.7], height_m: 0.75, texture: wood}
    - {name: s1_cabinet, pose: {x: 0.35, y: 2.2, theta_deg: 90}, size_m: [1.2, 0.4], height_m: 0.9, texture: wood}
    - {name: s2_desk, pose: {x: 16.0, y: 0.6}, size_m: [1.4, 0.7], height_m: 0.75, texture: wood}
    - {name: s2_desk_east, pose: {x: 23.4, y: 2.0, theta_deg: 90}, size_m: [1.4, 0.7], height_m: 0.75, texture: wood}

objects:
  # Smart objects: each carries a mote.
  - {name: book, mote_id: 1, pose: {x: 7.7, y: 8.0}, base_z_m: 0.9, shape: box, size_m: [0.06, 0.25], height_m: 0.32, texture: book}
  - {name: laptop, mote_id: 2, pose: {x: 2.0, y: 9.4, theta_deg: 90}, base_z_m: 0.75, shape: box, size_m: [0.24, 0.34], height_m: 0.22, texture: laptop}
  - {name: mug, mote_id: 3, pose: {x: 12.3, y: 9.4}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.22, height_m: 0.26, texture: mug}
  - {name: rocket_box, mote_id: 4, pose: {x: 14.5, y: 7.8}, base_z_m: 0.75, shape: box, size_m: [0.2, 0.2], height_m: 0.35,
     texture_file: /usr/lib/python3/dist-packages/skimage/data/rocket.jpg}
  - {name: plant_pot, mote_id: 5, pose: {x: 17.0, y: 9.4}, shape: cylinder, diameter_m: 0.3, height_m: 0.32, texture: plant_pot}
  - {name: shoe_box, mote_id: 6, pose: {x: 6.0, y: 2.0}, shape: box, size_m: [0.2, 0.35], height_m: 0.2, texture: shoe_box}
  - {name: phone, mote_id: 7, pose: {x: 9.0, y: 0.6}, base_z_m: 0.75, shape: box, size_m: [0.15, 0.08], height_m: 0.25, texture: phone}
  - {name: tin_can, mote_id: 8, pose: {x: 16.2, y: 0.6}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.12, height_m: 0.18, texture: tin_can}
  # Dummy objects: no mote. The first two are look-alikes of smart objects.
  - {name: mug_lookalike, pose: {x: 20.0, y: 9.4}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.22, height_m: 0.26, texture: mug_lookalike}
  - {name: book_lookalike, pose: {x: 23.7, y: 7.8}, base_z_m: 0.9, shape: box, size_m: [0.06, 0.25], height_m: 0.32, texture: book_lookalike}
  - {name: carton_1, pose: {x: 23.4, y: 5.0}, shape: box, size_m: [0.4, 0.3], height_m: 0.3, texture: cardboard}
  - {name: carton_2, pose: {x: 11.5, y: 3.5}, shape: box, size_m: [0.45, 0.35], height_m: 0.35, texture: cardboard}
  - {name: crate, pose: {x: 9.0, y: 9.5}, shape: box, size_m: [0.4, 0.4], height_m: 0.4, texture: wood}
  - {name: bin_1, pose: {x: 0.5, y: 0.5}, shape: cylinder, diameter_m: 0.3, height_m: 0.4, texture: plain_plastic}
  - {name: bin_2, pose: {x: 19.0, y: 3.5}, shape: cylinder, diameter_m: 0.3, height_m: 0.4, texture: plain_plastic}
  - {name: paper_stack, pose: {x: 3.2, y: 0.6}, base_z_m: 0.75, shape: box, size_m: [0.3, 0.22], height_m: 0.12, texture: paper_stack}
  - {name: metal_box, pose: {x: 0.5, y: 6.5}, shape: box, size_m: [0.3, 0.3], height_m: 0.3, texture: metal}

robot:
  start: {x: 1.0, y: 5.0, theta_deg: 0}

run:
  seed: 1

# Every mission setting is the default: the robot explores by itself and visits each mote it hears.
mission:
  floor_plan: true
