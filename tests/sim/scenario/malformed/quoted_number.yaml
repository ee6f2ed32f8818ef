# A quoted number is a string: the loader must not silently convert it.
world:
  bounds: {min: [0, 0], max: [10, 8]}
robot:
  start: {x: 1, y: 1}
  mass_kg: "9.0"
