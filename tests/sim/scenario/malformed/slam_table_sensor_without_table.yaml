world:
  bounds: {min: [0, 0], max: [10, 8]}
robot:
  start: {x: 1, y: 1}
radio:
  ranging: {enabled: true}
slam:
  sensor: {kind: table}
