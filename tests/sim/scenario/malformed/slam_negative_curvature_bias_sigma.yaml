world:
  bounds: {min: [0, 0], max: [10, 8]}
robot:
  start: {x: 1, y: 1}
slam:
  odometry_bias:
    curvature_sigma_rad_per_m: -0.01
