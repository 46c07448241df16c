# living_open: an open-plan living room of 7.0 x 5.8 m, ceiling 2.75 m, written by hand (sealed test
# room: experiments/generalisation/rooms-second/README.md). A mustard sofa stands free in the middle,
# facing a TV on a low media bench on the east wall, a console table on legs behind its back; a low
# coffee table on legs, two round ottomans and an armchair turned 340° round a rug. A square column
# stands free west of it; a desk corner, two bookcases and a reading chair turned 45° fill the west
# side, a loveseat and a sideboard the south wall, a low bench sits under the north window.
# x: -3.5 (west) .. 3.5 (east), z: -2.9 (north) .. 2.9 (south).
name: living_open
category: living_room
floor_height: 0.0
start: [-1.2, 0.6]
bounds: [-3.5, -2.9, 3.5, 2.9]
light: {direction: [0.25, -1.0, 0.4], ambient: 0.36}
cull_back_faces: false
objects:
  # shell: honey oak planks, warm white walls, a dusty blue striped east wall, a sand west wall
  - {mesh: floor.obj, collide: false, texture: ../../rooms/textures/planks.png, color: [0.85, 0.7, 0.55]}
  - {mesh: floor.obj, position: [0, 2.75, 0], rotation_deg: [180, 0, 0], collide: false, color: [0.96, 0.95, 0.92]}
  - {mesh: wall_w.obj, position: [0, 0, -2.9], color: [0.94, 0.9, 0.84]}
  - {mesh: wall_w.obj, position: [0, 0, 2.9], rotation_deg: [0, 180, 0], color: [0.93, 0.89, 0.83]}
  - {mesh: wall_d.obj, position: [-3.5, 0, 0], rotation_deg: [0, 90, 0], color: [0.84, 0.76, 0.6]}
  - {mesh: wall_d.obj, position: [3.5, 0, 0], rotation_deg: [0, 270, 0], texture: ../../rooms/textures/stripes.png, color: [0.55, 0.65, 0.8]}
  - {mesh: ../../../../scenes/living_room/meshes/window.obj, position: [0.5, 0, -2.84], collide: false}
  - {mesh: ../../../../scenes/bedroom/meshes/window_1.obj, position: [-2.4, 0, -2.84], collide: false}
  - {mesh: ../../../../scenes/living_room/meshes/door.obj, position: [0.6, 0, 2.86], rotation_deg: [0, 180, 0], collide: false}

  # the sitting group: sofa free in the room facing east, console table behind it, TV on the east wall
  - {mesh: ../../../../scenes/living_room/meshes/sofa.obj, align: floor_centre, position: [0.9, 0, 0.2], rotation_deg: [0, 90, 0], color: [0.8, 0.6, 0.2]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.2, 0.72, 0.2], scale: [0.34, 0.04, 1.6], texture: ../../rooms/textures/planks.png, color: [0.35, 0.24, 0.18]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.2, 0, -0.55], scale: [0.3, 0.72, 0.04], color: [0.1, 0.1, 0.1]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.2, 0, 0.95], scale: [0.3, 0.72, 0.04], color: [0.1, 0.1, 0.1]}
  - {mesh: ../../../../scenes/living_room/meshes/table_lamp.obj, position: [0.2, 0.18, -0.3]}
  - {mesh: ../../../../scenes/living_room/meshes/tv_stand.obj, align: floor_centre, position: [3.28, 0, 0.2], rotation_deg: [0, 270, 0], scale: [1.4, 0.8, 1], color: [0.2, 0.2, 0.22]}
  - {mesh: ../../../../scenes/living_room/meshes/tv.obj, position: [3.32, -0.1, 0.2], rotation_deg: [0, 270, 0], scale: [1.3, 1.3, 1]}

  # round the rug: a low coffee table on legs, two ottomans, an armchair turned 340°
  - {mesh: ../../../../scenes/living_room/meshes/rug.obj, align: floor_centre, position: [2.05, 0, 0.2], rotation_deg: [0, 90, 0], collide: false, texture: ../../rooms/textures/carpet.png, color: [0.7, 0.4, 0.3]}
  - {mesh: ../../rooms/meshes/box.obj, position: [2.0, 0.38, 0.2], scale: [0.6, 0.05, 1.05], color: [0.95, 0.95, 0.93]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.75, 0, -0.27], scale: [0.04, 0.38, 0.04], color: [0.55, 0.4, 0.28]}
  - {mesh: ../../rooms/meshes/box.obj, position: [2.25, 0, -0.27], scale: [0.04, 0.38, 0.04], color: [0.55, 0.4, 0.28]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.75, 0, 0.67], scale: [0.04, 0.38, 0.04], color: [0.55, 0.4, 0.28]}
  - {mesh: ../../rooms/meshes/box.obj, position: [2.25, 0, 0.67], scale: [0.04, 0.38, 0.04], color: [0.55, 0.4, 0.28]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [2.1, 0, -1.05], scale: [0.5, 0.42, 0.5], texture: ../../rooms/textures/carpet.png, color: [0.3, 0.5, 0.45]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [2.2, 0, 1.45], scale: [0.5, 0.42, 0.5], texture: ../../rooms/textures/carpet.png, color: [0.3, 0.5, 0.45]}
  - {mesh: ../../../../scenes/living_room/meshes/armchair.obj, align: floor_centre, position: [2.6, 0, -1.95], rotation_deg: [0, 340, 0], color: [0.25, 0.35, 0.55]}
  - {mesh: ../../../../scenes/living_room/meshes/plant_2.obj, align: floor_centre, position: [3.2, 0, -2.6]}
  - {mesh: ../../../../scenes/living_room/meshes/plant_1.obj, align: floor_centre, position: [3.2, 0, 2.6]}

  # a square column standing free
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.9, 0, -1.3], scale: [0.4, 2.75, 0.4], color: [0.9, 0.88, 0.84]}

  # the west side: a desk and chair in the north-west corner, two bookcases, a reading chair turned 45°
  - {mesh: ../../../../scenes/bedroom/meshes/desk.obj, align: floor_centre, position: [-2.6, 0, -2.6], color: [0.92, 0.92, 0.9]}
  - {mesh: ../../../../scenes/bedroom/meshes/chair.obj, align: floor_centre, position: [-2.55, 0, -2.0], rotation_deg: [0, 210, 0], color: [0.15, 0.15, 0.15]}
  - {mesh: ../../../../scenes/living_room/meshes/bookshelf.obj, align: floor_centre, position: [-3.35, 0, -0.9], rotation_deg: [0, 90, 0]}
  - {mesh: ../../../../scenes/living_room/meshes/bookshelf.obj, align: floor_centre, position: [-3.35, 0, 0.15], rotation_deg: [0, 90, 0]}
  - {mesh: ../../../../scenes/living_room/meshes/armchair.obj, align: floor_centre, position: [-2.75, 0, 1.55], rotation_deg: [0, 45, 0], color: [0.7, 0.3, 0.25]}
  - {mesh: ../../../../scenes/living_room/meshes/side_table.obj, align: floor_centre, position: [-3.2, 0, 2.1]}
  - {mesh: ../../../../scenes/living_room/meshes/floor_lamp.obj, align: floor_centre, position: [-3.2, 0, 2.6]}

  # the south wall: a loveseat facing north, a sideboard; the north wall: a low bench under the window
  - {mesh: ../../../../scenes/living_room/meshes/sofa.obj, align: floor_centre, position: [-1.0, 0, 2.45], rotation_deg: [0, 180, 0], scale: [0.7, 1, 1], color: [0.4, 0.55, 0.35]}
  - {mesh: ../../../../scenes/living_room/meshes/sideboard.obj, align: floor_centre, position: [1.9, 0, 2.66], rotation_deg: [0, 180, 0], color: [0.45, 0.32, 0.25]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.5, 0, -2.68], scale: [1.4, 0.45, 0.4], texture: ../../rooms/textures/planks.png, color: [0.55, 0.4, 0.3]}

  # lamps and pictures
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [1.5, 2.6, 0.2], scale: [0.6, 0.12, 0.6], collide: false, color: [0.98, 0.95, 0.85]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-2.2, 2.6, -0.8], scale: [0.45, 0.12, 0.45], collide: false, color: [0.98, 0.95, 0.85]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [-1.0, 1.2, 2.89], rotation_deg: [0, 180, 0], scale: [1.2, 0.7, 1], collide: false, texture: ../../rooms/textures/parquet.png, color: [0.3, 0.5, 0.8]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [-3.49, 1.3, 1.6], rotation_deg: [0, 90, 0], scale: [0.6, 0.8, 1], collide: false, texture: ../../rooms/textures/checker.png, color: [0.85, 0.45, 0.35]}
  - {mesh: ../../../../scenes/living_room/meshes/painting_2.obj, position: [-0.9, 0, -1.09], scale: [0.6, 1, 1], collide: false}
