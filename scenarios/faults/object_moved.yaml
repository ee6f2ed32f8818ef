# The office, with the shoe box (and its mote) carried from the south-east room's east wall to its middle at 120 s.
# Copes: the mote is heard from its new place, its estimate moves there, the camera search follows it.
base: ../office.yaml
faults:
  - {kind: object_moved, at_s: 120, object: shoe_box, to: {x: 6.8, y: 3.0, theta_deg: 90}}
