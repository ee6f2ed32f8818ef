# A start a hair outside the bounds: the message must show the hair.
world: {bounds: {min: [0, 0], max: [10, 10]}}
robot: {start: {x: 10.00001, y: 1}}
