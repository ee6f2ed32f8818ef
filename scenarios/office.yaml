# A cluttered office of 10 m x 8 m in three rooms (the paper's section 5 experiment, re-created).
#   West room  (x 0-4):            the entrance is at its south-west corner, where the robot starts.
#   South-east (x 4-10, y 0-4.5):  reached through the door at x = 4, y 2.9-4.1.
#   North-east (x 4-10, y 4.5-8):  doors at x = 4, y 5.9-7.1 (from the west room) and y = 4.5, x 6.4-7.6.
# Eight smart objects (mote ids 1-8) stand among sixteen dummies, two of them look-alikes of smart
# objects (same shape and colours, another pattern). Units are SI; angles in radians or *_deg.
name: office

world:
  bounds: {min: [0, 0], max: [10, 8]}
  walls:
    - {polygon: [[0, 0], [10, 0], [10, 8], [0, 8]], material: concrete, thickness_m: 0.2}
    - {points: [[4, 0], [4, 2.9]], material: drywall}
    - {points: [[4, 4.1], [4, 5.9]], material: drywall}
    - {points: [[4, 7.1], [4, 8]], material: drywall}
    - {points: [[4, 4.5], [6.4, 4.5]], material: drywall}
    - {points: [[7.6, 4.5], [10, 4.5]], material: drywall}
  furniture:
    - {name: west_desk_north, pose: {x: 1.5, y: 7.3}, size_m: [1.4, 0.7], height_m: 0.75, texture: wood}
    - {name: west_desk_south, pose: {x: 2.5, y: 2.0}, size_m: [1.4, 0.7], height_m: 0.75, texture: wood}
    - {name: west_cabinet, pose: {x: 0.25, y: 4.5, theta_deg: 90}, size_m: [1.2, 0.4], height_m: 0.9, texture: wood}
    - {name: se_desk_west, pose: {x: 6.0, y: 0.6}, size_m: [1.4, 0.7], height_m: 0.75, texture: wood}
    - {name: se_desk_east, pose: {x: 8.5, y: 0.6}, size_m: [1.4, 0.7], height_m: 0.75, texture: wood}
    - {name: se_cabinet, pose: {x: 9.75, y: 2.2, theta_deg: 90}, size_m: [1.2, 0.4], height_m: 0.9, texture: wood}
    - {name: ne_desk, pose: {x: 6.0, y: 7.4}, size_m: [1.4, 0.7], height_m: 0.75, texture: wood}
    - {name: ne_desk_east, pose: {x: 9.3, y: 6.6, theta_deg: 90}, size_m: [1.4, 0.7], height_m: 0.75, texture: wood}
    - {name: ne_table, pose: {x: 7.5, y: 6.3}, size_m: [0.8, 0.8], height_m: 0.75, texture: wood}
    - {name: ne_cabinet, pose: {x: 4.8, y: 5.2, theta_deg: 90}, size_m: [1.0, 0.4], height_m: 0.9, texture: wood}

objects:
  # Smart objects: each carries a mote.
  - {name: cereal_box, mote_id: 1, pose: {x: 0.35, y: 2.6}, shape: box, size_m: [0.1, 0.3], height_m: 0.4, texture: cereal_box}
  - {name: mug, mote_id: 2, pose: {x: 2.9, y: 2.1}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.22, height_m: 0.26, texture: mug}
  - {name: book, mote_id: 3, pose: {x: 0.3, y: 4.8, theta_deg: 0}, base_z_m: 0.9, shape: box, size_m: [0.06, 0.25], height_m: 0.32, texture: book}
  - {name: teapot, mote_id: 4, pose: {x: 6.2, y: 7.3}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.24, height_m: 0.26, texture: teapot}
  - {name: laptop, mote_id: 5, pose: {x: 6.0, y: 0.7, theta_deg: 90}, base_z_m: 0.75, shape: box, size_m: [0.24, 0.34], height_m: 0.22, texture: laptop}
  - {name: shoe_box, mote_id: 6, pose: {x: 9.3, y: 3.8}, shape: box, size_m: [0.2, 0.35], height_m: 0.2, texture: shoe_box}
  - {name: vase, mote_id: 7, pose: {x: 7.5, y: 6.3}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.16, height_m: 0.36, texture: vase}
  - {name: plant_pot, mote_id: 8, pose: {x: 9.5, y: 7.5}, shape: cylinder, diameter_m: 0.3, height_m: 0.32, texture: plant_pot}
  # Dummy objects: no mote. The first two are look-alikes of smart objects.
  - {name: cereal_box_lookalike, pose: {x: 5.0, y: 1.5}, shape: box, size_m: [0.3, 0.1], height_m: 0.4, texture: cereal_box_lookalike}
  - {name: mug_lookalike, pose: {x: 8.2, y: 0.7}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.22, height_m: 0.26, texture: mug_lookalike}
  - {name: carton_1, pose: {x: 3.5, y: 0.5}, shape: box, size_m: [0.4, 0.3], height_m: 0.3, texture: cardboard}
  - {name: carton_2, pose: {x: 0.5, y: 7.5}, shape: box, size_m: [0.45, 0.35], height_m: 0.35, texture: cardboard}
  - {name: carton_3, pose: {x: 5.0, y: 3.9}, shape: box, size_m: [0.35, 0.35], height_m: 0.25, texture: cardboard}
  - {name: crate_1, pose: {x: 3.6, y: 5.2}, shape: box, size_m: [0.4, 0.4], height_m: 0.4, texture: wood}
  - {name: crate_2, pose: {x: 9.5, y: 5.0}, shape: box, size_m: [0.4, 0.4], height_m: 0.4, texture: wood}
  - {name: bin_1, pose: {x: 1.2, y: 0.3}, shape: cylinder, diameter_m: 0.3, height_m: 0.4, texture: plain_plastic}
  - {name: bin_2, pose: {x: 7.0, y: 0.3}, shape: cylinder, diameter_m: 0.3, height_m: 0.4, texture: plain_plastic}
  - {name: paper_stack_1, pose: {x: 1.2, y: 7.3}, base_z_m: 0.75, shape: box, size_m: [0.3, 0.22], height_m: 0.12, texture: paper_stack}
  - {name: paper_stack_2, pose: {x: 8.8, y: 0.6}, base_z_m: 0.75, shape: box, size_m: [0.3, 0.22], height_m: 0.1, texture: paper_stack}
  - {name: cushion, pose: {x: 2.7, y: 4.9}, shape: box, size_m: [0.45, 0.45], height_m: 0.15, texture: fabric}
  - {name: metal_box, pose: {x: 9.7, y: 1.2}, shape: box, size_m: [0.3, 0.3], height_m: 0.3, texture: metal}
  - {name: toolbox, pose: {x: 5.5, y: 7.6}, shape: box, size_m: [0.4, 0.2], height_m: 0.2, texture: metal}
  - {name: binder, pose: {x: 5.7, y: 7.4}, base_z_m: 0.75, shape: box, size_m: [0.08, 0.3], height_m: 0.32, texture: plain_plastic}
  - {name: lamp_base, pose: {x: 7.7, y: 6.5}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.14, height_m: 0.2, texture: metal}

robot:
  start: {x: 0.8, y: 0.9, theta_deg: 30}
  wheel_base_m: 0.33
  wheel_radius_m: 0.0825
  body_length_m: 0.44
  body_width_m: 0.38
  mass_kg: 9.0
  max_wheel_speed_mps: 0.75
  max_wheel_accel_mps2: 1.0
  encoder_ticks_per_rev: 500
  odometry_error:
    left_radius_scale: 1.001
    right_radius_scale: 0.999
    wheel_base_scale: 1.005
    wheel_sigma_per_sqrt_m: 0.004
  # On a mast: from 0.45 m the 0.75 m desks hid most of the objects standing on them.
  camera_mount: {x_m: 0.15, y_m: 0.0, z_m: 1.0, pitch_deg: -10}
  mote_mount: {x_m: 0.0, y_m: 0.0, z_m: 0.40}

# One pass: through the west room, into the north-east room, the south-east room and back west.
route:
  waypoints:
    - [1.4, 1.2]
    - [1.4, 3.2]
    - [1.5, 5.6]
    - [3.0, 6.5]
    - [4.6, 6.5]
    - [6.0, 5.5]
    - [8.4, 5.3]
    - [7.0, 5.0]
    - [7.0, 3.8]
    - [8.5, 2.2]
    - [6.0, 1.8]
    - [4.8, 3.5]
    - [3.3, 3.5]
    - [1.4, 3.2]
  loop: false
  cruise_speed_mps: 0.4
  goal_tolerance_m: 0.2

run:
  duration_s: 900
  physics_step_s: 0.01
  seed: 1

# The robot's filter knows the building: the walls and their materials' losses (slam.wall_losses), and the
# channel's shadowing: 4 dB, correlated over 2 m of travel, tracked as a state of each mote's link, with 2 dB
# of fast fading on top (slam.track_shadowing; core/slam/correlated_shadowing.hpp). Against inflating each
# packet's variance instead (sigma_db 5, decorrelation 1 m), 20 paired seeds (bench/mission/README.md):
# coarse error -0.26 m [-0.39, -0.13], refined -0.050 m [-0.095, -0.006], all 8 recognised in 20 of 20 either way; on the exploration route alone (bench/slam/README.md,
# 100 seeds at 4 dB) mean mote error 0.97 -> 0.80 m, motes more than 5 m off 5 -> 1 of 800.
slam:
  sigma_db: 4
  wall_losses: true
  shadowing_decorrelation_m: 2
  track_shadowing: true
  independent_noise_db: 2

# The camera delivers what the robot can process: a MoBIF extraction takes about 70 ms.
camera:
  frame_rate_hz: 4

# The paper's experiment (section 5): after exploring the route, visit every mote the robot discovered,
# ask it for its descriptors, find its object with the camera and label it in the map.
mission:
  floor_plan: true
  search_radius_m: 1.5
  # Refine from 1.5 m: at 1.1 m the fused fixes pull the map harder than they deserve (20 paired seeds, 1.5 against 1.1: mote map -0.076 m [-0.153, 0.002], recognised
  # +0.45 [-0.06, 0.96], correct +0.25 [-0.32, 0.82]; bench/mission/README.md).
  standoff_m: 1.5
  viewpoints: 4
  # The sweep turns back across the estimate's direction to reach its other side; frames of headings already
  # described from the same place are not described again (4 Hz at 30 deg/s puts frames 7.5 deg apart, so 5 deg
  # drops only those). 20 paired seeds (bench/mission/README.md): wall time per run 41.0 -> 32.4 s
  # in the 2-job batch, refined +0.000 m [-0.010, 0.010], recognised -0.05 [-0.15, 0.05] (seed 7 stalled in a
  # door and missed the laptop after the cereal box was found a sweep earlier), mission time +2.7 s [-1.6, 7.1].
  scan_frame_spacing_deg: 5
  # A failed search is searched once more at the end if the mote's estimate has moved 1 m since: in 30 of 160
  # targets the particle filter had not converged when the robot set out, and twice its mean was 4-5 m off
  # (20 paired seeds: +0.1 objects recognised [-0.04, 0.24], mug in seed 5 and laptop in seed 6; nothing
  # changes before the retry; bench/mission/README.md).
  retry_moved_m: 1
  # A search that found nothing from every viewpoint tells SLAM the mote is not within 1 m of where it looked
  # (RangeOnlySlam::exclude): a particle filter that converged on the wrong place starts again elsewhere, and
  # the retry above then goes where the radio now puts it. 20 paired seeds (bench/mission/README.md):
  # all 8 in 20 of 20 instead of 18 (seed 5's teapot, seed 6's laptop, both 3.6-4.7 m off), refined and
  # coarse unchanged, mission time +2.6 s [-0.6, 5.7].
  not_seen_radius_m: 1
  # A stall that would close a door or the gap between two desks in the plan (its learned box adding more than
  # 5 m to the path) is the pose's fault: the robot retries the passage shifted across it, 0.25-0.45 m either
  # way, for at most 4 such stalls per target (core/robot/passage_probe.hpp). 60 paired seeds
  # (bench/mission/README.md): all 8 found in 32 of 60 instead of 26, recognised +0.20 [0.01, 0.39], placed
  # right +0.25 [0.08, 0.42], refined -0.01 m, coarse +0.02 m [-0.00, 0.04].
  max_learned_detour_m: 5
  # Steer and label by the SLAM pose: over 10 paired seeds it labelled 1.1 more objects correctly
  # (CI [0.01, 2.19]) and 0.9 fewer wrongly than dead reckoning, which drifts 1.0 m over a mission.
  localisation: slam
  # Each refined camera fix goes into the SLAM filter and the label is read from the fused map. Over 20
  # paired seeds (bench/mission/README.md): +0.65 objects associated correctly [-0.14, 1.44], -0.5 false
  # labels [-1.28, 0.28], refined error -0.10 m [-0.21, 0.01]; every figure moved the right way.
  fuse_camera: true
  # The floor compass: the tiles' lines give the heading modulo 90 degrees, a frame a second (every frame
  # while scanning), into SLAM. Without it the heading drifted by 6.5 degrees on average (up to 24) and took the
  # pose 0.42 m off; with it 0.4 degrees and 0.1 m. 20 paired seeds (bench/mission/README.md): all 8
  # in 17 instead of 13, placed right +1.55 [0.79, 2.31], refined error 0.46 -> 0.20 m [-0.37, -0.16].
  floor_compass: true
  # 5 m views are useless in rooms of 4-6 m, and 219 descriptors (32 KB) left about 6 per view; at 96 KB
  # about 650 blocks take 14 s to transfer. The robot looks from 0.85-1.65 m, so views at 1, 1.4 and 2 m
  # (bench_office_views: 0.50 -> 0.55 of mission-like views recognised) rather than 1, 2 and 3 m.
  descriptors: {distances_m: [1, 1.4, 2], step_deg: 30, budget_bytes: 98304}
