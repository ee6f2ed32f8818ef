world:
  bounds: {min: [0, 0], max: [10, 8]}
robot:
  start: {x: 1, y: 1}
radio:
  channel: {device_gain_sigma_db: -3}
