# A cluttered office of 10 m x 8 m in three rooms (the paper's section 5 experiment, re-created).
#   West room  (x 0-4):            the entrance is at its south-west corner, where the robot starts.
#   South-east (x 4-10, y 0-4.5):  reached through the door at x = 4, y 2.9-4.1.
#   North-east (x 4-10, y 4.5-8):  doors at x = 4, y 5.9-7.1 (from the west room) and y = 4.5, x 6.4-7.6.
# Eight smart objects (mote ids 1-8) stand among sixteen dummies, two of them look-alikes of smart
# objects (same shape and colours, another pattern). Units are SI; angles in radians or *_deg.
name: office

world:
  bounds: {min: [0, 0], max: [10, 8]}
  walls:
    - {polygon: [[0, 0], [10, 0], [10, 8], [0, 8]], material: concrete, thickness_m: 0.2}
    - {points: [[4, 0], [4, 2.9]], material: drywall}
    - {points: [[4, 4.1], [4, 5.9]], material: drywall}
    - {points: [[4, 7.1], [4, 8]], material: drywall}
    - {points: [[4, 4.5], [6.4, 4.5]], material: drywall}
    - {points: [[7.6, 4.5], [10, 4.5]], material: drywall}
  furniture:
    - {name: west_desk_north, pose: {x: 1.5, y: 7.3}, size_m: [1.4, 0.7], height_m: 0.75, texture: wood}
    - {name: west_desk_south, pose: {x: 2.5, y: 2.0}, size_m: [1.4, 0.7], height_m: 0.75, texture: wood}
    - {name: west_cabinet, pose: {x: 0.25, y: 4.5, theta_deg: 90}, size_m: [1.2, 0.4], height_m: 0.9, texture: wood}
    - {name: se_desk_west, pose: {x: 6.0, y: 0.6}, size_m: [1.4, 0.7], height_m: 0.75, texture: wood}
    - {name: se_desk_east, pose: {x: 8.5, y: 0.6}, size_m: [1.4, 0.7], height_m: 0.75, texture: wood}
    - {name: se_cabinet, pose: {x: 9.75, y: 2.2, theta_deg: 90}, size_m: [1.2, 0.4], height_m: 0.9, texture: wood}
    - {name: ne_desk, pose: {x: 6.0, y: 7.4}, size_m: [1.4, 0.7], height_m: 0.75, texture: wood}
    - {name: ne_desk_east, pose: {x: 9.3, y: 6.6, theta_deg: 90}, size_m: [1.4, 0.7], height_m: 0.75, texture: wood}
    - {name: ne_table, pose: {x: 7.5, y: 6.3}, size_m: [0.8, 0.8], height_m: 0.75, texture: wood}
    - {name: ne_cabinet, pose: {x: 4.8, y: 5.2, theta_deg: 90}, size_m: [1.0, 0.4], height_m: 0.9, texture: wood}

objects:
  # Smart objects: each carries a mote.
  - {name: cereal_box, mote_id: 1, pose: {x: 0.35, y: 2.6}, shape: box, size_m: [0.1, 0.3], height_m: 0.4, texture: cereal_box}
  - {name: mug, mote_id: 2, pose: {x: 2.9, y: 2.1}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.22, height_m: 0.26, texture: mug}
  - {name: book, mote_id: 3, pose: {x: 0.3, y: 4.8, theta_deg: 0}, base_z_m: 0.9, shape: box, size_m: [0.06, 0.25], height_m: 0.32, texture: book}
  - {name: teapot, mote_id: 4, pose: {x: 6.2, y: 7.3}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.24, height_m: 0.26, texture: teapot}
  - {name: laptop, mote_id: 5, pose: {x: 6.0, y: 0.7, theta_deg: 90}, base_z_m: 0.75, shape: box, size_m: [0.24, 0.34], height_m: 0.22, texture: laptop}
  - {name: shoe_box, mote_id: 6, pose: {x: 9.3, y: 3.8}, shape: box, size_m: [0.2, 0.35], height_m: 0.2, texture: shoe_box}
  - {name: vase, mote_id: 7, pose: {x: 7.5, y: 6.3}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.16, height_m: 0.36, texture: vase}
  - {name: plant_pot, mote_id: 8, pose: {x: 9.5, y: 7.5}, shape: cylinder, diameter_m: 0.3, height_m: 0.32, texture: plant_pot}
  # Dummy objects: no mote. The first two are look-alikes of smart objects.
  - {name: cereal_box_lookalike, pose: {x: 5.0, y: 1.5}, shape: box, size_m: [0.3, 0.1], height_m: 0.4, texture: cereal_box_lookalike}
  - {name: mug_lookalike, pose: {x: 8.2, y: 0.7}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.22, height_m: 0.26, texture: mug_lookalike}
  - {name: carton_1, pose: {x: 3.5, y: 0.5}, shape: box, size_m: [0.4, 0.3], height_m: 0.3, texture: cardboard}
  - {name: carton_2, pose: {x: 0.5, y: 7.5}, shape: box, size_m: [0.45, 0.35], height_m: 0.35, texture: cardboard}
  - {name: carton_3, pose: {x: 5.0, y: 3.9}, shape: box, size_m: [0.35, 0.35], height_m: 0.25, texture: cardboard}
  - {name: crate_1, pose: {x: 3.6, y: 5.2}, shape: box, size_m: [0.4, 0.4], height_m: 0.4, texture: wood}
  - {name: crate_2, pose: {x: 9.5, y: 5.0}, shape: box, size_m: [0.4, 0.4], height_m: 0.4, texture: wood}
  - {name: bin_1, pose: {x: 1.2, y: 0.3}, shape: cylinder, diameter_m: 0.3, height_m: 0.4, texture: plain_plastic}
  - {name: bin_2, pose: {x: 7.0, y: 0.3}, shape: cylinder, diameter_m: 0.3, height_m: 0.4, texture: plain_plastic}
  - {name: paper_stack_1, pose: {x: 1.2, y: 7.3}, base_z_m: 0.75, shape: box, size_m: [0.3, 0.22], height_m: 0.12, texture: paper_stack}
  - {name: paper_stack_2, pose: {x: 8.8, y: 0.6}, base_z_m: 0.75, shape: box, size_m: [0.3, 0.22], height_m: 0.1, texture: paper_stack}
  - {name: cushion, pose: {x: 2.7, y: 4.9}, shape: box, size_m: [0.45, 0.45], height_m: 0.15, texture: fabric}
  - {name: metal_box, pose: {x: 9.7, y: 1.2}, shape: box, size_m: [0.3, 0.3], height_m: 0.3, texture: metal}
  - {name: toolbox, pose: {x: 5.5, y: 7.6}, shape: box, size_m: [0.4, 0.2], height_m: 0.2, texture: metal}
  - {name: binder, pose: {x: 5.7, y: 7.4}, base_z_m: 0.75, shape: box, size_m: [0.08, 0.3], height_m: 0.32, texture: plain_plastic}
  - {name: lamp_base, pose: {x: 7.7, y: 6.5}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.14, height_m: 0.2, texture: metal}

robot:
  start: {x: 0.8, y: 0.9, theta_deg: 30}
  wheel_base_m: 0.33
  wheel_radius_m: 0.0825
  body_length_m: 0.44
  body_width_m: 0.38
  mass_kg: 9.0
  max_wheel_speed_mps: 0.75
  max_wheel_accel_mps2: 1.0
  encoder_ticks_per_rev: 500
  odometry_error:
    left_radius_scale: 1.001
    right_radius_scale: 0.999
    wheel_base_scale: 1.005
    wheel_sigma_per_sqrt_m: 0.004

# One pass: through the west room, into the north-east room, the south-east room and back west.
route:
  waypoints:
    - [1.4, 1.2]
    - [1.4, 3.2]
    - [1.5, 5.6]
    - [3.0, 6.5]
    - [4.6, 6.5]
    - [6.0, 5.5]
    - [8.4, 5.3]
    - [7.0, 5.0]
    - [7.0, 3.8]
    - [8.5, 2.2]
    - [6.0, 1.8]
    - [4.8, 3.5]
    - [3.3, 3.5]
    - [1.4, 3.2]
  loop: false
  cruise_speed_mps: 0.4
  goal_tolerance_m: 0.2

run:
  duration_s: 900
  physics_step_s: 0.01
  seed: 1

# Every setting of the robot's software is the default (scenarios/README.md); why each default is what it is,
# with its measured effect on this office: bench/mission/README.md.
# The paper's experiment (section 5): after exploring the route, visit every mote the robot discovered,
# ask it for its descriptors, find its object with the camera and label it in the map.
mission: {}
