# Relative texture files resolve against this file's folder; angles may be given in degrees; a built-in
# texture may name a variant.
name: textured
world:
  bounds: {min: [-5, -4], max: [5, 4]}
  materials:
    plasterboard: {loss_db: 3.5}
  walls:
    - {points: [[0, -4], [0, -1]], material: plasterboard}
  furniture:
    - {name: shelf, pose: {x: 3, y: 3, theta: -0.25}, size_m: [1.2, 0.4], texture: wood, texture_variant: 2}
objects:
  - name: poster
    mote_id: 65534
    pose: {x: 2, y: -2, theta_deg: 270}
    size_m: [0.4, 0.05]
    height_m: 0.6
    texture_file: textures/label.png
  - {name: can, pose: {x: -2, y: 2}, shape: cylinder, diameter_m: 0.066, height_m: 0.12, texture: metal, texture_variant: 1000}
robot:
  start: {x: -3, y: -3, theta_deg: -45}
  camera_mount: {pitch_deg: -10, yaw: 0.1}
  odometry_error: {wheel_sigma_per_sqrt_m: 0.02}
route:
  waypoints: [[-3, 0], [3, 0]]
  cruise_speed_mps: 0.30000000000000004
  localisation: slam
slam: {odometry_bias: {curvature_sigma_rad_per_m: 0.01, turn_scale_sigma: 0.005}}
run:
  duration_s: 12.5
  physics_step_s: 0.005
  seed: 424242
  outputs: {events: false, map_png: false, map_video: true, map_video_period_s: 2.5}
radio:
  channel: {path_loss_exponent: 2.7, fading_rayleigh: true}
  mac: {max_be: 6}
  energy: {rx_ma: 19.7}
