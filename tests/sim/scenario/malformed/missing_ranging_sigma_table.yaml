world:
  bounds: {min: [0, 0], max: [10, 8]}
robot:
  start: {x: 1, y: 1}
radio:
  ranging: {enabled: true, sigma_table_file: no_such_table.csv}
