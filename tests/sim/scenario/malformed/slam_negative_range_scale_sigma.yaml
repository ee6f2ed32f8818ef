world:
  bounds: {min: [0, 0], max: [10, 8]}
robot:
  start: {x: 1, y: 1}
slam:
  self_calibration:
    range_scale_sigma: -0.1
