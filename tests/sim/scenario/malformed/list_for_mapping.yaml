# robot.start is a pose mapping {x, y, theta}, not a list.
world:
  bounds: {min: [0, 0], max: [10, 8]}
robot:
  start: [1, 1]
