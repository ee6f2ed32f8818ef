# The shortest whole mission, for the test suite: one 6 m x 5 m room, two smart objects on the floor and
# a look-alike of one of them (same shape and colours, another pattern), a short exploration loop.
# Clouds are built from fewer reference views than the office's (1 and 2 m, every 45 degrees) so a cold
# descriptor cache costs seconds, not minutes.
name: mission_small

world:
  bounds: {min: [0, 0], max: [6, 5]}
  walls:
    - {polygon: [[0, 0], [6, 0], [6, 5], [0, 5]], material: concrete, thickness_m: 0.2}
  furniture:
    - {name: desk, pose: {x: 3.0, y: 4.5}, size_m: [1.4, 0.7], height_m: 0.75, texture: wood}

objects:
  - {name: cereal_box, mote_id: 1, pose: {x: 5.4, y: 1.0, theta_deg: 180}, shape: box, size_m: [0.1, 0.3], height_m: 0.4, texture: cereal_box}
  - {name: shoe_box, mote_id: 2, pose: {x: 0.8, y: 3.9, theta_deg: -45}, shape: box, size_m: [0.2, 0.35], height_m: 0.2, texture: shoe_box}
  - {name: cereal_box_lookalike, pose: {x: 5.4, y: 3.8, theta_deg: 180}, shape: box, size_m: [0.1, 0.3], height_m: 0.4, texture: cereal_box_lookalike}
  - {name: carton, pose: {x: 2.0, y: 0.5}, shape: box, size_m: [0.4, 0.3], height_m: 0.3, texture: cardboard}

robot:
  start: {x: 1.0, y: 1.0, theta_deg: 0}
  camera_mount: {x_m: 0.15, y_m: 0.0, z_m: 1.0, pitch_deg: -10}
  mote_mount: {x_m: 0.0, y_m: 0.0, z_m: 0.40}
  odometry_error:
    left_radius_scale: 1.001
    right_radius_scale: 0.999
    wheel_base_scale: 1.005
    wheel_sigma_per_sqrt_m: 0.004

route:
  waypoints:
    - [3.0, 1.2]
    - [4.4, 2.5]
    - [3.0, 3.3]
    - [1.6, 2.5]
  loop: false
  cruise_speed_mps: 0.4
  goal_tolerance_m: 0.2

run:
  duration_s: 240
  seed: 1

slam:
  sigma_db: 8

camera:
  frame_rate_hz: 4

mission:
  floor_plan: true
  search_radius_m: 1.5
  standoff_m: 1.1
  descriptors: {distances_m: [1, 2], step_deg: 45}
