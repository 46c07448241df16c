# bathroom_narrow: a long, narrow bathroom of 3.0 x 5.2 m, ceiling 2.6 m, written by hand (sealed
# test room: experiments/generalisation/rooms-second/README.md). A low bathtub (0.5 m) lies across
# the north end beside a corner shower with a diagonal opening of 0.7 m; a double vanity and the
# washing machine stand on the west wall, a toilet and a bidet on the east wall. A partition 1.1 m
# high from the east wall leaves a passage of 0.7 m to the dry south half: a low bench, a linen
# cupboard, a towel radiator, a laundry basket and a plant.
# x: -1.5 (west) .. 1.5 (east), z: -2.6 (north) .. 2.6 (south).
name: bathroom_narrow
category: bathroom
floor_height: 0.0
start: [0.0, 1.4]
bounds: [-1.5, -2.6, 1.5, 2.6]
light: {direction: [0.2, -1.0, -0.4], ambient: 0.44}
cull_back_faces: false
objects:
  # shell: warm grey checker floor, a deep blue tiled north wall, cream stripes, pale blue-grey paint
  - {mesh: floor.obj, collide: false, texture: ../../rooms/textures/checker.png, color: [0.75, 0.72, 0.7]}
  - {mesh: floor.obj, position: [0, 2.6, 0], rotation_deg: [180, 0, 0], collide: false, color: [0.97, 0.97, 0.97]}
  - {mesh: wall_w.obj, position: [0, 0, -2.6], texture: ../../rooms/textures/tiles.png, color: [0.3, 0.42, 0.62]}
  - {mesh: wall_w.obj, position: [0, 0, 2.6], rotation_deg: [0, 180, 0], color: [0.94, 0.94, 0.92]}
  - {mesh: wall_d.obj, position: [-1.5, 0, 0], rotation_deg: [0, 90, 0], texture: ../../rooms/textures/stripes.png, color: [0.92, 0.88, 0.75]}
  - {mesh: wall_d.obj, position: [1.5, 0, 0], rotation_deg: [0, 270, 0], color: [0.78, 0.84, 0.9]}
  - {mesh: ../../../../scenes/bathroom/meshes/door.obj, position: [0.75, 0, 2.56], rotation_deg: [0, 180, 0], collide: false}
  - {mesh: ../../../../scenes/kitchen/meshes/window_2.obj, position: [-0.65, 0.2, -2.54], collide: false}

  # the low bathtub across the north end: shell, water, taps
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.65, 0, -2.22], scale: [1.7, 0.5, 0.76], color: [0.96, 0.96, 0.96]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.65, 0.5, -2.22], scale: [1.56, 0.005, 0.62], collide: false, color: [0.62, 0.8, 0.86]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-1.42, 0.5, -2.22], scale: [0.06, 0.18, 0.06], collide: false, color: [0.75, 0.62, 0.3]}

  # the corner shower: tray, two glass sides with a diagonal opening between them, a head
  - {mesh: ../../rooms/meshes/box.obj, position: [0.95, 0, -2.1], scale: [1.1, 0.03, 1.0], collide: false, color: [0.93, 0.93, 0.93]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.4, 0, -2.33], scale: [0.03, 2.0, 0.55], color: [0.72, 0.84, 0.88]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.22, 0, -1.6], scale: [0.55, 2.0, 0.03], color: [0.72, 0.84, 0.88]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [1.3, 2.05, -2.45], scale: [0.22, 0.03, 0.22], collide: false, color: [0.75, 0.62, 0.3]}

  # the west wall: a double vanity with mirrors, the washing machine
  - {mesh: ../../../../scenes/bathroom/meshes/vanity.obj, align: floor_centre, position: [-1.25, 0, -1.15], rotation_deg: [0, 90, 0], color: [0.55, 0.4, 0.28]}
  - {mesh: ../../../../scenes/bathroom/meshes/vanity.obj, align: floor_centre, position: [-1.25, 0, -0.41], rotation_deg: [0, 90, 0], color: [0.55, 0.4, 0.28]}
  - {mesh: ../../../../scenes/bathroom/meshes/mirror.obj, position: [-1.49, 0, -1.15], rotation_deg: [0, 90, 0]}
  - {mesh: ../../../../scenes/bathroom/meshes/mirror.obj, position: [-1.49, 0, -0.41], rotation_deg: [0, 90, 0]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.2, 0, 0.25], scale: [0.6, 0.85, 0.6], color: [0.95, 0.95, 0.96]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-0.88, 0.22, 0.25], rotation_deg: [0, 0, 90], scale: [0.4, 0.03, 0.4], collide: false, color: [0.3, 0.32, 0.36]}

  # the east wall: toilet and a bidet of boxes
  - {mesh: ../../../../scenes/bathroom/meshes/toilet.obj, align: floor_centre, position: [1.16, 0, -0.55], rotation_deg: [0, 270, 0]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.25, 0, -1.15], scale: [0.5, 0.4, 0.36], color: [0.97, 0.97, 0.97]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.43, 0.4, -1.15], scale: [0.14, 0.12, 0.3], color: [0.97, 0.97, 0.97]}

  # the partition, 1.1 m high, from the east wall: 0.7 m between its end and the washing machine
  - {mesh: ../../rooms/meshes/box.obj, position: [0.65, 0, 0.25], scale: [1.7, 1.1, 0.12], texture: ../../rooms/textures/tiles.png, color: [0.3, 0.42, 0.62]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.65, 1.1, 0.25], scale: [1.74, 0.04, 0.18], color: [0.9, 0.9, 0.88]}
  - {mesh: ../../../../scenes/living_room/meshes/plant_3.obj, align: floor_centre, position: [1.25, 1.14, 0.25], scale: [0.6, 0.6, 0.6], collide: false}

  # the dry south half: a low bench with towels, a linen cupboard, a towel radiator, a basket, a plant
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.28, 0, 1.45], scale: [0.42, 0.45, 1.2], texture: ../../rooms/textures/planks.png, color: [0.7, 0.55, 0.38]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.28, 0.45, 1.2], scale: [0.34, 0.16, 0.4], texture: ../../rooms/textures/stripes.png, color: [0.9, 0.45, 0.35]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.2, 0, 0.95], scale: [0.6, 2.1, 0.7], color: [0.94, 0.94, 0.92]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.46, 0.25, 1.8], scale: [0.08, 1.1, 0.55], texture: ../../rooms/textures/stripes.png, color: [0.8, 0.8, 0.82]}
  - {mesh: ../../../../scenes/bathroom/meshes/laundry_basket.obj, align: floor_centre, position: [-0.95, 0, 2.35], color: [0.35, 0.55, 0.5]}
  - {mesh: ../../../../scenes/living_room/meshes/plant_2.obj, align: floor_centre, position: [-1.25, 0, 2.35]}

  # lights and a picture
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [0, 2.5, -1.2], scale: [0.35, 0.1, 0.35], collide: false, color: [0.98, 0.98, 0.95]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [0, 2.5, 1.4], scale: [0.35, 0.1, 0.35], collide: false, color: [0.98, 0.98, 0.95]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [-0.3, 1.2, 2.59], rotation_deg: [0, 180, 0], scale: [0.6, 0.6, 1], collide: false, texture: ../../rooms/textures/parquet.png, color: [0.85, 0.55, 0.3]}
