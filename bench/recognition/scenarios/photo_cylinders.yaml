# Small cylinders on side tables: six wrapped in real photographs (scikit-image's sample images, Debian
# package python3-skimage) and six in built-in smart textures, size for size (diameters 0.10-0.25 m), one
# per table 3 m apart in one 13 m x 9.5 m room, so that bench_office_views can look at each from 0.8-2 m.
name: photo_cylinders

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
  - {name: coffee, mote_id: 1, pose: {x: 2, y: 2}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.10, height_m: 0.12,
     texture_file: /usr/lib/python3/dist-packages/skimage/data/coffee.png}
  - {name: chelsea, mote_id: 2, pose: {x: 5, y: 2}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.13, height_m: 0.15,
     texture_file: /usr/lib/python3/dist-packages/skimage/data/chelsea.png}
  - {name: astronaut, mote_id: 3, pose: {x: 8, y: 2}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.16, height_m: 0.2,
     texture_file: /usr/lib/python3/dist-packages/skimage/data/astronaut.png}
  - {name: rocket, mote_id: 4, pose: {x: 11, y: 2}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.19, height_m: 0.22,
     texture_file: /usr/lib/python3/dist-packages/skimage/data/rocket.jpg}
  - {name: motorcycle, mote_id: 5, pose: {x: 2, y: 4.75}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.22, height_m: 0.2,
     texture_file: /usr/lib/python3/dist-packages/skimage/data/motorcycle_left.png}
  - {name: retina, mote_id: 6, pose: {x: 5, y: 4.75}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.25, height_m: 0.28,
     texture_file: /usr/lib/python3/dist-packages/skimage/data/retina.jpg}
  - {name: mug, mote_id: 7, pose: {x: 8, y: 4.75}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.10, height_m: 0.12, texture: mug}
  - {name: tin_can, mote_id: 8, pose: {x: 11, y: 4.75}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.13, height_m: 0.15, texture: tin_can}
  - {name: vase, mote_id: 9, pose: {x: 2, y: 7.5}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.16, height_m: 0.2, texture: vase}
  - {name: teapot, mote_id: 10, pose: {x: 5, y: 7.5}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.19, height_m: 0.22, texture: teapot}
  - {name: plant_pot, mote_id: 11, pose: {x: 8, y: 7.5}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.22, height_m: 0.2, texture: plant_pot}
  - {name: phone, mote_id: 12, pose: {x: 11, y: 7.5}, base_z_m: 0.75, shape: cylinder, diameter_m: 0.25, height_m: 0.28, texture: phone}

robot:
  start: {x: 0.8, y: 0.9, theta_deg: 30}
  camera_mount: {x_m: 0.15, y_m: 0.0, z_m: 1.0, pitch_deg: -10}

camera:
  frame_rate_hz: 4

# The office's mission and descriptor settings (scenarios/office.yaml).
mission:
  floor_plan: true
  search_radius_m: 1.5
  standoff_m: 1.5
  descriptors: {distances_m: [1, 1.4, 2], step_deg: 30, budget_bytes: 98304}
