# The office, with a burst of interference over the whole building while the mission transfers descriptors:
# 80 % of the frames any node would receive are lost from 130 s to 190 s.
# Copes: the transfers re-request what is missing; a failed one is tried again at the end.
base: ../office.yaml
faults:
  - {kind: interference, at_s: 130, until_s: 190, loss_rate: 0.8}
