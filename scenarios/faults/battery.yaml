# The office, with the cereal box's mote on a battery holding 3 J: its radio (about 39 mW on average in the office) runs it down
# mid-mission, and then it stops for good.
# Copes: as a dead mote: given up with its reason if it was not yet labelled.
base: ../office.yaml
faults:
  - {kind: battery, at_s: 0, mote: cereal_box, capacity_j: 3}
