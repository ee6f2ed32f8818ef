# The office, with the robot carried at 250 s, when every mote is in the map (the last joins at 169-236 s in seeds 1-5),
# from wherever the mission has it (seed 1: on its way to the teapot in the north-east room) into the west room,
# facing east. Copes (bench/faults/README.md): declared lost, found again from the mapped motes, its pose back
# and staying back, and the mission completed with its objects.
base: ../office.yaml
faults:
  - {kind: kidnap, at_s: 250, to: {x: 2.0, y: 3.5, theta_deg: 0}}
