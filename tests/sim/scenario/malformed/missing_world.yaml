name: no_world
robot:
  start: {x: 1, y: 1}
