# The office, with the laptop's mote dying for good mid-mission.
# Copes: given up with the reason (mote silent), not retried (it is never heard again), the mission goes on.
base: ../office.yaml
faults:
  - {kind: mote_off, at_s: 100, mote: laptop}
