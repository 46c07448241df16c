# lobby_miniworld: the entrance lobby of an office building, 6.8 x 5.6 m, ceiling 3.2 m, written by
# hand (sealed test room: experiments/generalisation/rooms-second/README.md). Unlike the generator's
# rooms: a reception counter with a return in the north-east corner, entered behind through a staff
# gap of 0.7 m, with an office chair, a back desk and a sign; two square columns and a plinth turned
# 30° standing free; a waiting area of concrete benches (one turned 20°) and a low round table;
# potted trees, wet-floor cones, a bin drum, lift doors and a roller shutter, portraits. The benches,
# trees, cones, drum, desk, chair, a bottle, a rubber duck and every wall, floor and picture texture
# come from the installed Python package miniworld (package: paths, docs/scenes.md; pip install
# miniworld); nothing of it is copied here.
# x: -3.4 (west) .. 3.4 (east), z: -2.8 (north) .. 2.8 (south).
name: lobby_miniworld
category: other
floor_height: 0.0
start: [0.2, 1.3]
bounds: [-3.4, -2.8, 3.4, 2.8]
light: {direction: [-0.2, -1.0, -0.35], ambient: 0.45}
cull_back_faces: false
objects:
  # shell: black and white floor tiles, stucco, a cinder block west wall, a concrete ceiling with grates
  - {mesh: floor.obj, collide: false, texture: "package:miniworld/textures/floor_tiles_bw_1.png"}
  - {mesh: floor.obj, position: [0, 3.2, 0], rotation_deg: [180, 0, 0], collide: false, texture: "package:miniworld/textures/concrete_1.png"}
  - {mesh: wall_w.obj, position: [0, 0, -2.8], texture: "package:miniworld/textures/stucco_1.png"}
  - {mesh: wall_w.obj, position: [0, 0, 2.8], rotation_deg: [0, 180, 0], texture: "package:miniworld/textures/concrete_4.png"}
  - {mesh: wall_d.obj, position: [-3.4, 0, 0], rotation_deg: [0, 90, 0], texture: "package:miniworld/textures/cinder_blocks_1.png"}
  - {mesh: wall_d.obj, position: [3.4, 0, 0], rotation_deg: [0, 270, 0], texture: "package:miniworld/textures/stucco_1.png"}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.5, 3.17, 0.5], scale: [0.8, 0.03, 0.8], collide: false, texture: "package:miniworld/textures/airduct_grate_1.png"}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.5, 3.17, 0.5], scale: [0.8, 0.03, 0.8], collide: false, texture: "package:miniworld/textures/airduct_grate_1.png"}

  # the entrance on the south wall: two red steel doors, a grille mat, two wet-floor cones, a bin drum
  - {mesh: ../../rooms/meshes/plane.obj, position: [-0.48, 0, 2.79], rotation_deg: [0, 180, 0], scale: [0.95, 2.2, 1], collide: false, texture: "package:miniworld/textures/door_steel_red.png"}
  - {mesh: ../../rooms/meshes/plane.obj, position: [0.48, 0, 2.79], rotation_deg: [0, 180, 0], scale: [0.95, 2.2, 1], collide: false, texture: "package:miniworld/textures/door_steel_red.png"}
  - {mesh: ../../rooms/meshes/box.obj, position: [0, 0, 2.35], scale: [1.8, 0.01, 0.8], collide: false, texture: "package:miniworld/textures/metal_grill_1.png"}
  - {mesh: "package:miniworld/meshes/cone.obj", units: cm, scale: [1.6, 1.6, 1.6], align: floor_centre, position: [1.05, 0, 1.75], texture: "package:miniworld/meshes/cone.png"}
  - {mesh: "package:miniworld/meshes/cone.obj", units: cm, scale: [1.6, 1.6, 1.6], align: floor_centre, position: [-1.2, 0, 2.0], texture: "package:miniworld/meshes/cone.png"}
  - {mesh: "package:miniworld/meshes/barrel.obj", scale: [0.6, 0.7, 0.6], align: floor_centre, position: [1.5, 0, 2.5], texture: "package:miniworld/meshes/barrel.png"}

  # reception in the north-east corner: counter and return, 0.7 m staff gap at the east wall
  - {mesh: ../../rooms/meshes/box.obj, position: [1.85, 0, -1.0], scale: [1.7, 1.1, 0.5], texture: "package:miniworld/textures/wood_planks_1.png"}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.25, 0, -1.83], scale: [0.5, 1.1, 1.15], texture: "package:miniworld/textures/wood_planks_1.png"}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.85, 1.1, -1.02], scale: [1.8, 0.05, 0.62], texture: "package:miniworld/textures/concrete_2.png"}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.25, 1.1, -1.86], scale: [0.62, 0.05, 1.2], texture: "package:miniworld/textures/concrete_2.png"}
  - {mesh: "package:miniworld/meshes/duckie.obj", units: cm, scale: [12, 12, 12], align: floor_centre, position: [2.4, 1.15, -1.0], rotation_deg: [0, 200, 0], texture: "package:miniworld/meshes/duckie.png", collide: false}
  - {mesh: "package:miniworld/meshes/office_chair.obj", units: cm, scale: [2, 2, 2], align: floor_centre, position: [2.0, 0, -1.65], rotation_deg: [0, 160, 0], texture: "package:miniworld/meshes/office_chair.png"}
  - {mesh: "package:miniworld/meshes/office_desk.obj", units: cm, scale: [1.8, 1.2, 2.0], align: floor_centre, position: [2.45, 0, -2.45], texture: "package:miniworld/meshes/office_desk.png"}
  - {mesh: ../../rooms/meshes/plane.obj, position: [2.1, 1.5, -2.79], scale: [1.3, 0.65, 1], collide: false, texture: "package:miniworld/textures/marble_2.png"}

  # two square columns standing free
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.5, 0, -1.3], scale: [0.45, 3.2, 0.45], texture: "package:miniworld/textures/concrete_3.png"}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.7, 0, 0.2], scale: [0.45, 3.2, 0.45], texture: "package:miniworld/textures/concrete_3.png"}

  # the waiting area: concrete benches (miniworld's barrier, scaled down), one turned 20°, a low round table
  - {mesh: "package:miniworld/meshes/barrier.obj", scale: [0.45, 0.4, 0.55], align: floor_centre, position: [-3.1, 0, -0.2], rotation_deg: [0, 90, 0], texture: "package:miniworld/meshes/barrier.png"}
  - {mesh: "package:miniworld/meshes/barrier.obj", scale: [0.45, 0.4, 0.55], align: floor_centre, position: [-1.5, 0, 0.95], rotation_deg: [0, 20, 0], texture: "package:miniworld/meshes/barrier.png"}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-2.2, 0, -0.3], scale: [0.65, 0.4, 0.65], texture: "package:miniworld/textures/wood_planks_1.png"}

  # a plinth turned 30° with a glass bottle on it
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.7, 0, -1.75], rotation_deg: [0, 30, 0], scale: [0.6, 0.9, 0.6], texture: "package:miniworld/textures/concrete_4.png"}
  - {mesh: "package:miniworld/meshes/potion.obj", scale: [0.2, 0.2, 0.2], align: floor_centre, position: [-1.7, 0.9, -1.75], texture: "package:miniworld/meshes/potion.png", collide: false}

  # potted trees in concrete planters
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-3.0, 0, -2.4], scale: [0.55, 0.45, 0.55], texture: "package:miniworld/textures/concrete_2.png"}
  - {mesh: "package:miniworld/meshes/tree_pine.obj", scale: [0.2, 0.2, 0.2], align: floor_centre, position: [-3.0, 0.45, -2.4], collide: false}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-3.0, 0, 2.4], scale: [0.55, 0.45, 0.55], texture: "package:miniworld/textures/concrete_2.png"}
  - {mesh: "package:miniworld/meshes/tree_pine.obj", scale: [0.2, 0.2, 0.2], align: floor_centre, position: [-3.0, 0.45, 2.4], rotation_deg: [0, 120, 0], collide: false}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [3.0, 0, 1.0], scale: [0.6, 0.45, 0.6], texture: "package:miniworld/textures/concrete_2.png"}
  - {mesh: "package:miniworld/meshes/tree.obj", units: cm, scale: [4, 4, 4], align: floor_centre, position: [3.0, 0.45, 1.0], collide: false}

  # the west wall: brushed steel lift doors in a frame, a white roller shutter
  - {mesh: ../../rooms/meshes/plane.obj, position: [-3.39, 0, -1.3], rotation_deg: [0, 90, 0], scale: [1.35, 2.3, 1], collide: false, color: [0.3, 0.3, 0.32]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [-3.38, 0, -1.6], rotation_deg: [0, 90, 0], scale: [0.58, 2.15, 1], collide: false, texture: "package:miniworld/textures/door_doom_1.png"}
  - {mesh: ../../rooms/meshes/plane.obj, position: [-3.38, 0, -1.0], rotation_deg: [0, 90, 0], scale: [0.58, 2.15, 1], collide: false, texture: "package:miniworld/textures/door_doom_1.png"}
  - {mesh: ../../rooms/meshes/plane.obj, position: [-3.39, 0, 1.3], rotation_deg: [0, 90, 0], scale: [1.4, 2.0, 1], collide: false, texture: "package:miniworld/textures/door_garage_white.png"}

  # portraits on the east wall and the first column, ceiling lights
  - {mesh: ../../rooms/meshes/plane.obj, position: [3.39, 1.4, 0.0], rotation_deg: [0, 270, 0], scale: [0.5, 0.65, 1], collide: false, texture: "package:miniworld/textures/portraits/edmund_blair_leighton1.png"}
  - {mesh: ../../rooms/meshes/plane.obj, position: [3.39, 1.4, 1.9], rotation_deg: [0, 270, 0], scale: [0.5, 0.65, 1], collide: false, texture: "package:miniworld/textures/portraits/frederick_leighton1.png"}
  - {mesh: ../../rooms/meshes/plane.obj, position: [-0.5, 1.4, -1.07], scale: [0.35, 0.45, 1], collide: false, texture: "package:miniworld/textures/portraits/jean-leon_gerome1.png"}
  - {mesh: ../../rooms/meshes/plane.obj, position: [-1.6, 1.4, -2.79], scale: [0.6, 0.75, 1], collide: false, texture: "package:miniworld/textures/portraits/giovanni_bellini1.png"}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.0, 3.14, -0.9], scale: [1.6, 0.04, 0.3], collide: false, color: [1.0, 1.0, 0.97]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.9, 3.14, -1.2], scale: [1.4, 0.04, 0.3], collide: false, color: [1.0, 1.0, 0.97]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.6, 3.14, 1.8], scale: [1.4, 0.04, 0.3], collide: false, color: [1.0, 1.0, 0.97]}
