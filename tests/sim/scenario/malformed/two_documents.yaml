# A second YAML document after the scenario: not read, so an error rather than silently ignored.
world: {bounds: {min: [0, 0], max: [4, 4]}}
robot: {start: {x: 1, y: 1}}
---
robot: {start: {x: 2, y: 2}}
