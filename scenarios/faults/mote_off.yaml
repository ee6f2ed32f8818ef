# The office, with the laptop's mote losing power mid-mission and coming back (a reboot: nothing pending).
# Copes: the transfer that finds it silent is given up with its reason, and tried once more at the end once
# the mote answers again (core/robot/target_queue.hpp).
base: ../office.yaml
faults:
  - {kind: mote_off, at_s: 100, until_s: 220, mote: laptop}
