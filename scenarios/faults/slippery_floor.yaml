# The office, with a slippery patch (wet floor) across the west room's middle: the wheels slip 40 %.
# Copes: odometry over-counts there; SLAM absorbs it from the motes; measured as the pose error coming back.
base: ../office.yaml
faults:
  - {kind: slippery_floor, at_s: 0, area: {min: [0.2, 2.5], max: [3.8, 4.5]}, slip: 0.4}
