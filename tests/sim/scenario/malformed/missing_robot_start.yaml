world:
  bounds: {min: [0, 0], max: [10, 8]}
robot:
  wheel_base_m: 0.33
