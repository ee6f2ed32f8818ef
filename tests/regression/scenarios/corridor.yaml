# Regression scenario: a 6 m x 3 m corridor with a side room behind a door at x = 4; the route is a
# straight leg, a slight turn through the door and a stop by the desk (the route finishes at about 11.5 s).
# Two smart objects and one dummy. Contact-free along the route, so its metrics move only when the
# models or the controller change.
name: corridor

world:
  bounds: {min: [0, 0], max: [6, 3]}
  walls:
    - {polygon: [[0, 0], [6, 0], [6, 3], [0, 3]], material: concrete, thickness_m: 0.2}
    - {points: [[4, 0], [4, 1.2]], material: drywall}
    - {points: [[4, 2.2], [4, 3]], material: drywall}
  furniture:
    - {name: desk, pose: {x: 5.2, y: 2.5}, size_m: [1.0, 0.6], height_m: 0.75, texture: wood}

objects:
  - {name: mug, mote_id: 1, pose: {x: 5.2, y: 2.5}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.22, height_m: 0.26, texture: mug}
  - {name: book, mote_id: 2, pose: {x: 2.0, y: 2.7}, shape: box, size_m: [0.06, 0.25], height_m: 0.32, texture: book}
  - {name: carton, pose: {x: 1.0, y: 0.4}, shape: box, size_m: [0.4, 0.3], height_m: 0.3, texture: cardboard}

robot:
  start: {x: 0.6, y: 1.5, theta_deg: 0}
  wheel_base_m: 0.33
  wheel_radius_m: 0.0825
  body_length_m: 0.44
  body_width_m: 0.38
  mass_kg: 9.0
  max_wheel_speed_mps: 0.75
  max_wheel_accel_mps2: 1.0
  encoder_ticks_per_rev: 500
  odometry_error:
    left_radius_scale: 1.002
    right_radius_scale: 0.998
    wheel_base_scale: 1.01
    wheel_sigma_per_sqrt_m: 0.005

route:
  waypoints:
    - [3.3, 1.6]
    - [4.6, 1.7]
    - [5.2, 1.4]
  loop: false
  cruise_speed_mps: 0.4
  goal_tolerance_m: 0.2

run:
  duration_s: 15
  physics_step_s: 0.01
  seed: 1
