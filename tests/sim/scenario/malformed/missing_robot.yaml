world:
  bounds: {min: [0, 0], max: [10, 8]}
