# Every mission and camera key set away from its default, so the written scenario must carry each one to
# load back the same (write_scenario_test).
world:
  bounds: {min: [0, 0], max: [10, 8]}
robot:
  start: {x: 1, y: 1}
objects:
  - {name: mug, pose: {x: 5, y: 4}, shape: cylinder, diameter_m: 0.08, height_m: 0.1, texture: mug, mote_id: 3, descriptor_method: orb}
slam:
  sigma_db: 5
camera:
  width: 320
  height: 240
  hfov_deg: 70
  k1: -0.05
  k2: 0.01
  frame_rate_hz: 6
  exposure: {mode: fixed, exposure_ms: 12, gain: 2, max_exposure_ms: 25, max_gain: 8}
  sensor: {full_well_e: 8000, read_noise_e: 4, gamma: 2.0, noise: false}
  blur: {max_subframes: 12, max_px_per_subframe: 1.5}
mission:
  targets: [mug]
  floor_plan: false
  explore_timeout_s: 300
  search_radius_m: 1.4
  standoff_m: 1.1
  scan_turn_rate_deg: 30
  scan_half_width_deg: 90
  scan_frame_spacing_deg: 4
  viewpoints: 5
  retry_moved_m: 0.8
  not_seen_radius_m: 0.7
  max_learned_detour_m: 4
  phase_timeout_s: 60
  sleep_s: 12
  refine_frames: 4
  localisation: slam
  fuse_camera: true
  floor_compass: true
  floor_grid_angle_deg: 15
  compass_period_s: 2.5
  descriptors: {method: sift, distances_m: [1, 2], step_deg: 45, budget_bytes: 65536}
