# The office, with the camera delivering nothing for 120 s during the mission.
# Copes: a sweep without a frame is no evidence the object is not there: the target is tried again at the end.
base: ../office.yaml
faults:
  - {kind: camera_outage, at_s: 130, until_s: 250}
