# The office, with the door between the west room and the south-east room (x = 4, y 2.9 to 4.1) closed
# from 120 s to 260 s: a box the robot is not told of.
# Copes: the planner learns the obstacle it bumps into and routes around, by the north door.
base: ../office.yaml
faults:
  - {kind: blocked_passage, at_s: 120, until_s: 260, area: {min: [3.85, 2.9], max: [4.15, 4.1]}}
