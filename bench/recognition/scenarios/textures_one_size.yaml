# Every built-in smart texture on the same cylinder (0.16 m across, 0.24 m tall, a generated building's tin
# can) on a side table, one per table 2.75-3 m apart in one 13 m x 9.5 m room, with the mission's default camera
# and descriptor settings: bench_office_views then compares the designs at one size and one distance, so a
# design the robot cannot recognise at mission distances shows as such (bench/recognition/README.md).
name: textures_one_size

world:
  bounds: {min: [0, 0], max: [13, 9.5]}
  walls:
    - {polygon: [[0, 0], [13, 0], [13, 9.5], [0, 9.5]], material: concrete, thickness_m: 0.2}
  furniture:
    - {name: t11, pose: {x: 2, y: 2}, size_m: [0.5, 0.5], height_m: 0.75, texture: wood}
    - {name: t12, pose: {x: 5, y: 2}, size_m: [0.5, 0.5], height_m: 0.75, texture: wood}
    - {name: t13, pose: {x: 8, y: 2}, size_m: [0.5, 0.5], height_m: 0.75, texture: wood}
    - {name: t14, pose: {x: 11, y: 2}, size_m: [0.5, 0.5], height_m: 0.75, texture: wood}
    - {name: t21, pose: {x: 2, y: 4.75}, size_m: [0.5, 0.5], height_m: 0.75, texture: wood}
    - {name: t22, pose: {x: 5, y: 4.75}, size_m: [0.5, 0.5], height_m: 0.75, texture: wood}
    - {name: t23, pose: {x: 8, y: 4.75}, size_m: [0.5, 0.5], height_m: 0.75, texture: wood}
    - {name: t24, pose: {x: 11, y: 4.75}, size_m: [0.5, 0.5], height_m: 0.75, texture: wood}
    - {name: t31, pose: {x: 2, y: 7.5}, size_m: [0.5, 0.5], height_m: 0.75, texture: wood}
    - {name: t32, pose: {x: 5, y: 7.5}, size_m: [0.5, 0.5], height_m: 0.75, texture: wood}
    - {name: t33, pose: {x: 8, y: 7.5}, size_m: [0.5, 0.5], height_m: 0.75, texture: wood}
    - {name: t34, pose: {x: 11, y: 7.5}, size_m: [0.5, 0.5], height_m: 0.75, texture: wood}

objects:
  - {name: board_game, mote_id: 1, pose: {x: 2, y: 2}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.16, height_m: 0.24, texture: board_game}
  - {name: book, mote_id: 2, pose: {x: 5, y: 2}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.16, height_m: 0.24, texture: book}
  - {name: cereal_box, mote_id: 3, pose: {x: 8, y: 2}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.16, height_m: 0.24, texture: cereal_box}
  - {name: laptop, mote_id: 4, pose: {x: 11, y: 2}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.16, height_m: 0.24, texture: laptop}
  - {name: mug, mote_id: 5, pose: {x: 2, y: 4.75}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.16, height_m: 0.24, texture: mug}
  - {name: phone, mote_id: 6, pose: {x: 5, y: 4.75}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.16, height_m: 0.24, texture: phone}
  - {name: plant_pot, mote_id: 7, pose: {x: 8, y: 4.75}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.16, height_m: 0.24, texture: plant_pot}
  - {name: shoe_box, mote_id: 8, pose: {x: 11, y: 4.75}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.16, height_m: 0.24, texture: shoe_box}
  - {name: teapot, mote_id: 9, pose: {x: 2, y: 7.5}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.16, height_m: 0.24, texture: teapot}
  - {name: tin_can, mote_id: 10, pose: {x: 5, y: 7.5}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.16, height_m: 0.24, texture: tin_can}
  - {name: toy_car, mote_id: 11, pose: {x: 8, y: 7.5}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.16, height_m: 0.24, texture: toy_car}
  - {name: vase, mote_id: 12, pose: {x: 11, y: 7.5}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.16, height_m: 0.24, texture: vase}

robot:
  start: {x: 0.8, y: 0.9, theta_deg: 30}
  camera_mount: {x_m: 0.15, y_m: 0.0, z_m: 1.0, pitch_deg: -10}

camera:
  frame_rate_hz: 4

mission: {}
