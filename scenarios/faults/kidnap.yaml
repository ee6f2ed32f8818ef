# The office, with the robot carried from wherever it is at 60 s (exploring) into the north-east room: before any
# mote is in the map (the first joins at 82-84 s), so only the motes the initialisers have placed can find it.
# Copes: the SLAM estimate is thrown off; the mission must not crash or hang, and the estimate is measured coming
# back (metrics faults.schedule[0].pose_recovered_after_s) from the motes already mapped.
base: ../office.yaml
faults:
  - {kind: kidnap, at_s: 60, to: {x: 7.0, y: 5.6, theta_deg: 0}}
