world:
  bounds: {min: [0, 0], max: [10, 8]}
robot:
  start: {x: 1, y: 1}
  odometry_error:
    wheel_base_scale: 1.01
    left_radius_scal: 1.003
