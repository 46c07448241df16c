# classroom_miniworld: a classroom of 6.4 x 5.2 m, ceiling 3.0 m, written by hand (sealed test room:
# experiments/generalisation/rooms-second/README.md). Unlike the generator's rooms: three rows of
# three pupils' desks with chairs face a chalkboard on the north wall, with aisles of 0.65 m between
# them; one desk is turned 15° with its chair; the teacher's desk on legs stands turned 10° at the
# front. Steel lockers line the east wall, low cupboards with a globe sit under the west windows, a
# round low table with three stools stands in the south-west corner. The desks, chairs, the globe
# and every wall, floor and picture texture come from the installed Python package miniworld
# (package: paths, docs/scenes.md; pip install miniworld); nothing of it is copied here.
# x: -3.2 (west) .. 3.2 (east), z: -2.6 (north) .. 2.6 (south).
name: classroom_miniworld
category: other
floor_height: 0.0
start: [-1.05, -1.6]
bounds: [-3.2, -2.6, 3.2, 2.6]
light: {direction: [0.4, -1.0, 0.2], ambient: 0.45}
cull_back_faces: false
objects:
  # shell: wooden planks, painted cinder block walls, a plain north wall, a concrete ceiling
  - {mesh: floor.obj, collide: false, texture: "package:miniworld/textures/wood_planks_1.png"}
  - {mesh: floor.obj, position: [0, 3.0, 0], rotation_deg: [180, 0, 0], collide: false, texture: "package:miniworld/textures/concrete_3.png", color: [0.95, 0.95, 0.95]}
  - {mesh: wall_w.obj, position: [0, 0, -2.6], texture: "package:miniworld/textures/white_1.png", color: [0.9, 0.93, 0.8]}
  - {mesh: wall_w.obj, position: [0, 0, 2.6], rotation_deg: [0, 180, 0], texture: "package:miniworld/textures/cinder_blocks_1.png", color: [0.85, 0.9, 0.95]}
  - {mesh: wall_d.obj, position: [-3.2, 0, 0], rotation_deg: [0, 90, 0], texture: "package:miniworld/textures/cinder_blocks_1.png", color: [0.85, 0.9, 0.95]}
  - {mesh: wall_d.obj, position: [3.2, 0, 0], rotation_deg: [0, 270, 0], texture: "package:miniworld/textures/cinder_blocks_1.png", color: [0.85, 0.9, 0.95]}
  - {mesh: ../../../../scenes/kitchen/meshes/window_1.obj, position: [-3.14, 0.1, -1.2], rotation_deg: [0, 90, 0], collide: false}
  - {mesh: ../../../../scenes/kitchen/meshes/window_1.obj, position: [-3.14, 0.1, 0.6], rotation_deg: [0, 90, 0], collide: false}
  - {mesh: ../../../../scenes/kitchen/meshes/door.obj, position: [3.16, 0, -1.7], rotation_deg: [0, 270, 0], collide: false}

  # the chalkboard on the north wall: a frame, the board, a chalk ledge
  - {mesh: ../../rooms/meshes/plane.obj, position: [-0.5, 0.85, -2.59], scale: [3.2, 1.3, 1], collide: false, texture: "package:miniworld/textures/wood_planks_1.png"}
  - {mesh: ../../rooms/meshes/plane.obj, position: [-0.5, 0.9, -2.58], scale: [3.1, 1.2, 1], collide: false, texture: "package:miniworld/textures/concrete_1.png", color: [0.2, 0.34, 0.25]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.5, 0.88, -2.55], scale: [3.1, 0.03, 0.08], collide: false, color: [0.85, 0.85, 0.82]}

  # the teacher's desk on legs, turned 10°, and its chair
  - {mesh: ../../rooms/meshes/box.obj, position: [1.6, 0.72, -1.75], rotation_deg: [0, 10, 0], scale: [1.3, 0.05, 0.65], texture: "package:miniworld/textures/wood_planks_1.png"}
  - {mesh: ../../rooms/meshes/box.obj, position: [2.24, 0, -1.56], rotation_deg: [0, 10, 0], scale: [0.05, 0.72, 0.05], color: [0.25, 0.25, 0.27]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.06, 0, -1.35], rotation_deg: [0, 10, 0], scale: [0.05, 0.72, 0.05], color: [0.25, 0.25, 0.27]}
  - {mesh: ../../rooms/meshes/box.obj, position: [2.14, 0, -2.15], rotation_deg: [0, 10, 0], scale: [0.05, 0.72, 0.05], color: [0.25, 0.25, 0.27]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.96, 0, -1.94], rotation_deg: [0, 10, 0], scale: [0.05, 0.72, 0.05], color: [0.25, 0.25, 0.27]}
  - {mesh: "package:miniworld/meshes/office_chair.obj", units: cm, scale: [1.7, 1.7, 1.7], align: floor_centre, position: [1.55, 0, -2.25], rotation_deg: [0, 190, 0], texture: "package:miniworld/meshes/office_chair.png"}

  # three rows of pupils' desks facing north (miniworld's desk and chair, smaller), aisles of 0.65 m
  - {mesh: "package:miniworld/meshes/office_desk.obj", units: cm, scale: [1.2, 1.15, 1.6], align: floor_centre, position: [-1.75, 0, -0.9], rotation_deg: [0, 180, 0], texture: "package:miniworld/meshes/office_desk.png"}
  - {mesh: "package:miniworld/meshes/office_chair.obj", units: cm, scale: [1.7, 1.7, 1.7], align: floor_centre, position: [-1.75, 0, -0.4], texture: "package:miniworld/meshes/office_chair.png"}
  - {mesh: "package:miniworld/meshes/office_desk.obj", units: cm, scale: [1.2, 1.15, 1.6], align: floor_centre, position: [-0.3, 0, -0.9], rotation_deg: [0, 180, 0], texture: "package:miniworld/meshes/office_desk.png"}
  - {mesh: "package:miniworld/meshes/office_chair.obj", units: cm, scale: [1.7, 1.7, 1.7], align: floor_centre, position: [-0.3, 0, -0.4], texture: "package:miniworld/meshes/office_chair.png"}
  - {mesh: "package:miniworld/meshes/office_desk.obj", units: cm, scale: [1.2, 1.15, 1.6], align: floor_centre, position: [1.15, 0, -0.9], rotation_deg: [0, 180, 0], texture: "package:miniworld/meshes/office_desk.png"}
  - {mesh: "package:miniworld/meshes/office_chair.obj", units: cm, scale: [1.7, 1.7, 1.7], align: floor_centre, position: [1.15, 0, -0.4], texture: "package:miniworld/meshes/office_chair.png"}
  - {mesh: "package:miniworld/meshes/office_desk.obj", units: cm, scale: [1.2, 1.15, 1.6], align: floor_centre, position: [-1.75, 0, 0.4], rotation_deg: [0, 180, 0], texture: "package:miniworld/meshes/office_desk.png"}
  - {mesh: "package:miniworld/meshes/office_chair.obj", units: cm, scale: [1.7, 1.7, 1.7], align: floor_centre, position: [-1.75, 0, 0.9], texture: "package:miniworld/meshes/office_chair.png"}
  - {mesh: "package:miniworld/meshes/office_desk.obj", units: cm, scale: [1.2, 1.15, 1.6], align: floor_centre, position: [-0.3, 0, 0.4], rotation_deg: [0, 195, 0], texture: "package:miniworld/meshes/office_desk.png"}
  - {mesh: "package:miniworld/meshes/office_chair.obj", units: cm, scale: [1.7, 1.7, 1.7], align: floor_centre, position: [-0.17, 0, 0.9], rotation_deg: [0, 15, 0], texture: "package:miniworld/meshes/office_chair.png"}
  - {mesh: "package:miniworld/meshes/office_desk.obj", units: cm, scale: [1.2, 1.15, 1.6], align: floor_centre, position: [1.15, 0, 0.4], rotation_deg: [0, 180, 0], texture: "package:miniworld/meshes/office_desk.png"}
  - {mesh: "package:miniworld/meshes/office_chair.obj", units: cm, scale: [1.7, 1.7, 1.7], align: floor_centre, position: [1.15, 0, 0.9], texture: "package:miniworld/meshes/office_chair.png"}
  - {mesh: "package:miniworld/meshes/office_desk.obj", units: cm, scale: [1.2, 1.15, 1.6], align: floor_centre, position: [-1.75, 0, 1.7], rotation_deg: [0, 180, 0], texture: "package:miniworld/meshes/office_desk.png"}
  - {mesh: "package:miniworld/meshes/office_chair.obj", units: cm, scale: [1.7, 1.7, 1.7], align: floor_centre, position: [-1.75, 0, 2.2], texture: "package:miniworld/meshes/office_chair.png"}
  - {mesh: "package:miniworld/meshes/office_desk.obj", units: cm, scale: [1.2, 1.15, 1.6], align: floor_centre, position: [-0.3, 0, 1.7], rotation_deg: [0, 180, 0], texture: "package:miniworld/meshes/office_desk.png"}
  - {mesh: "package:miniworld/meshes/office_chair.obj", units: cm, scale: [1.7, 1.7, 1.7], align: floor_centre, position: [-0.3, 0, 2.2], texture: "package:miniworld/meshes/office_chair.png"}
  - {mesh: "package:miniworld/meshes/office_desk.obj", units: cm, scale: [1.2, 1.15, 1.6], align: floor_centre, position: [1.15, 0, 1.7], rotation_deg: [0, 180, 0], texture: "package:miniworld/meshes/office_desk.png"}
  - {mesh: "package:miniworld/meshes/office_chair.obj", units: cm, scale: [1.7, 1.7, 1.7], align: floor_centre, position: [1.15, 0, 2.2], texture: "package:miniworld/meshes/office_chair.png"}

  # the east wall: four steel lockers; the west wall: low cupboards under the windows, a globe
  - {mesh: ../../rooms/meshes/box.obj, position: [2.97, 0, 0.25], scale: [0.45, 1.8, 0.45], texture: "package:miniworld/textures/door_doom_1.png"}
  - {mesh: ../../rooms/meshes/box.obj, position: [2.97, 0, 0.71], scale: [0.45, 1.8, 0.45], texture: "package:miniworld/textures/door_doom_1.png"}
  - {mesh: ../../rooms/meshes/box.obj, position: [2.97, 0, 1.17], scale: [0.45, 1.8, 0.45], texture: "package:miniworld/textures/door_doom_1.png"}
  - {mesh: ../../rooms/meshes/box.obj, position: [2.97, 0, 1.63], scale: [0.45, 1.8, 0.45], texture: "package:miniworld/textures/door_doom_1.png"}
  - {mesh: ../../rooms/meshes/box.obj, position: [-3.0, 0, -0.3], scale: [0.4, 0.75, 2.6], texture: "package:miniworld/textures/wood_planks_1.png", color: [0.85, 0.75, 0.6]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-3.0, 0.75, -0.8], scale: [0.1, 0.12, 0.1], collide: false, color: [0.2, 0.2, 0.2]}
  - {mesh: "package:miniworld/meshes/ball_blue.obj", scale: [0.13, 0.13, 0.13], align: floor_centre, position: [-3.0, 0.87, -0.8], collide: false}

  # the south-west corner: a round low table and three stools
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-2.3, 0, 1.85], scale: [0.9, 0.5, 0.9], texture: "package:miniworld/textures/wood_planks_1.png"}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-2.35, 0, 1.0], scale: [0.32, 0.36, 0.32], texture: "package:miniworld/textures/metal_grill_2.png"}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-1.45, 0, 1.95], scale: [0.32, 0.36, 0.32], texture: "package:miniworld/textures/metal_grill_2.png"}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-2.9, 0, 2.35], scale: [0.32, 0.36, 0.32], texture: "package:miniworld/textures/metal_grill_2.png"}

  # portraits on the south wall, a clock, ceiling lights
  - {mesh: ../../rooms/meshes/plane.obj, position: [-0.6, 1.4, 2.59], rotation_deg: [0, 180, 0], scale: [0.5, 0.65, 1], collide: false, texture: "package:miniworld/textures/portraits/alessandro_allori1.png"}
  - {mesh: ../../rooms/meshes/plane.obj, position: [0.6, 1.4, 2.59], rotation_deg: [0, 180, 0], scale: [0.5, 0.65, 1], collide: false, texture: "package:miniworld/textures/portraits/bouguereau_william-adolphe1.png"}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [1.9, 2.2, -2.6], rotation_deg: [90, 0, 0], scale: [0.35, 0.04, 0.35], collide: false, texture: "package:miniworld/textures/white_1.png", color: [0.95, 0.95, 0.9]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.0, 2.94, -0.5], scale: [1.5, 0.04, 0.3], collide: false, color: [1.0, 1.0, 0.97]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.0, 2.94, -0.5], scale: [1.5, 0.04, 0.3], collide: false, color: [1.0, 1.0, 0.97]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.0, 2.94, 1.3], scale: [1.5, 0.04, 0.3], collide: false, color: [1.0, 1.0, 0.97]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.0, 2.94, 1.3], scale: [1.5, 0.04, 0.3], collide: false, color: [1.0, 1.0, 0.97]}
