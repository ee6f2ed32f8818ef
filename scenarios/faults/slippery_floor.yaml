# The office, with a slippery patch (wet floor) on the west room's route, 1.6 m x 1.2 m: the wheels slip 20 %.
# Copes: odometry over-counts there; SLAM absorbs it from the motes; measured as the pose error coming back.
base: ../office.yaml
faults:
  - {kind: slippery_floor, at_s: 0, area: {min: [0.6, 2.6], max: [2.2, 3.8]}, slip: 0.2}
