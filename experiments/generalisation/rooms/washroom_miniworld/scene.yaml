# washroom_miniworld: a public washroom of 5.0 x 4.2 m, ceiling 2.7 m, written by hand (sealed test
# room: experiments/generalisation/rooms/README.md). Unlike the generator's bathrooms: three toilet
# stalls with wooden partitions and open steel doors along the north wall, a long marble counter
# with three basins and one wide mirror on the south wall, two urinals with a screen on the east
# wall, a first-aid box. Every texture and the first-aid box come from the installed Python package
# miniworld (package: paths, docs/scenes.md; pip install miniworld); nothing of it is copied here.
# x: -2.5 (west) .. 2.5 (east), z: -2.1 (north) .. 2.1 (south).
name: washroom_miniworld
category: bathroom
floor_height: 0.0
start: [0.9, 0.4]
bounds: [-2.5, -2.1, 2.5, 2.1]
light: {direction: [0.2, -1.0, 0.3], ambient: 0.5}
cull_back_faces: false
objects:
  # shell: white floor tiles, marble walls, a tiled ceiling
  - {mesh: floor.obj, collide: false, texture: "package:miniworld/textures/floor_tiles_white.png"}
  - {mesh: floor.obj, position: [0, 2.7, 0], rotation_deg: [180, 0, 0], collide: false, texture: "package:miniworld/textures/ceiling_tiles_1.png"}
  - {mesh: wall_w.obj, position: [0, 0, -2.1], texture: "package:miniworld/textures/marble_1.png"}
  - {mesh: wall_w.obj, position: [0, 0, 2.1], rotation_deg: [0, 180, 0], texture: "package:miniworld/textures/marble_1.png"}
  - {mesh: wall_d.obj, position: [-2.5, 0, 0], rotation_deg: [0, 90, 0], texture: "package:miniworld/textures/marble_1.png"}
  - {mesh: wall_d.obj, position: [2.5, 0, 0], rotation_deg: [0, 270, 0], texture: "package:miniworld/textures/marble_1.png"}
  - {mesh: ../meshes/plane.obj, position: [-2.49, 0, 0.7], rotation_deg: [0, 90, 0], scale: [0.95, 2.1, 1], collide: false, texture: "package:miniworld/textures/door_steel_brown.png"}

  # three stalls, 1 m wide and 1.5 m deep: partitions, front panels, doors swung open inwards, toilets
  - {mesh: ../meshes/box.obj, position: [-1.5, 0.12, -1.35], scale: [0.04, 1.85, 1.5], texture: "package:miniworld/textures/wood_2.png"}
  - {mesh: ../meshes/box.obj, position: [-0.5, 0.12, -1.35], scale: [0.04, 1.85, 1.5], texture: "package:miniworld/textures/wood_2.png"}
  - {mesh: ../meshes/box.obj, position: [0.5, 0.12, -1.35], scale: [0.04, 1.85, 1.5], texture: "package:miniworld/textures/wood_2.png"}
  - {mesh: ../meshes/box.obj, position: [-2.35, 0.12, -0.6], scale: [0.3, 1.85, 0.04], texture: "package:miniworld/textures/wood_2.png"}
  - {mesh: ../meshes/box.obj, position: [-1.35, 0.12, -0.6], scale: [0.3, 1.85, 0.04], texture: "package:miniworld/textures/wood_2.png"}
  - {mesh: ../meshes/box.obj, position: [-0.35, 0.12, -0.6], scale: [0.3, 1.85, 0.04], texture: "package:miniworld/textures/wood_2.png"}
  - {mesh: ../meshes/box.obj, position: [-1.54, 0.12, -0.92], scale: [0.03, 1.8, 0.6], texture: "package:miniworld/textures/door_steel_grey.png"}
  - {mesh: ../meshes/box.obj, position: [-0.54, 0.12, -0.92], scale: [0.03, 1.8, 0.6], texture: "package:miniworld/textures/door_steel_grey.png"}
  - {mesh: ../meshes/box.obj, position: [0.46, 0.12, -0.92], scale: [0.03, 1.8, 0.6], texture: "package:miniworld/textures/door_steel_grey.png"}
  - {mesh: ../../../../scenes/bathroom/meshes/toilet.obj, align: floor_centre, position: [-2.0, 0, -1.76], color: [0.97, 0.97, 0.97]}
  - {mesh: ../../../../scenes/bathroom/meshes/toilet.obj, align: floor_centre, position: [-1.0, 0, -1.76], color: [0.97, 0.97, 0.97]}
  - {mesh: ../../../../scenes/bathroom/meshes/toilet.obj, align: floor_centre, position: [0.0, 0, -1.76], color: [0.97, 0.97, 0.97]}

  # the basin counter and its mirror on the south wall
  - {mesh: ../meshes/box.obj, position: [-0.9, 0, 1.82], scale: [2.6, 0.85, 0.56], texture: "package:miniworld/textures/marble_2.png"}
  - {mesh: ../meshes/cylinder.obj, position: [-1.75, 0.85, 1.8], scale: [0.42, 0.06, 0.34], color: [0.95, 0.95, 0.95]}
  - {mesh: ../meshes/cylinder.obj, position: [-0.9, 0.85, 1.8], scale: [0.42, 0.06, 0.34], color: [0.95, 0.95, 0.95]}
  - {mesh: ../meshes/cylinder.obj, position: [-0.05, 0.85, 1.8], scale: [0.42, 0.06, 0.34], color: [0.95, 0.95, 0.95]}
  - {mesh: ../meshes/plane.obj, position: [-0.9, 1.1, 2.09], rotation_deg: [0, 180, 0], scale: [2.5, 0.9, 1], collide: false, color: [0.72, 0.8, 0.84]}
  - {mesh: ../meshes/box.obj, position: [0.75, 1.2, 2.02], scale: [0.3, 0.35, 0.14], color: [0.75, 0.75, 0.78]}
  - {mesh: ../../../../scenes/kitchen/meshes/trash_bin.obj, align: floor_centre, position: [1.2, 0, 1.85], color: [0.6, 0.6, 0.62]}

  # urinals and a screen on the east wall; the first-aid box by the door
  - {mesh: ../meshes/box.obj, position: [2.33, 0.45, -1.3], scale: [0.34, 0.6, 0.32], color: [0.96, 0.96, 0.96]}
  - {mesh: ../meshes/box.obj, position: [2.33, 0.45, -0.5], scale: [0.34, 0.6, 0.32], color: [0.96, 0.96, 0.96]}
  - {mesh: ../meshes/box.obj, position: [2.3, 0.4, -0.9], scale: [0.4, 1.2, 0.03], texture: "package:miniworld/textures/wood_2.png"}
  - {mesh: "package:miniworld/meshes/medkit.obj", units: cm, scale: [0.6, 0.6, 0.6], align: centre, position: [-2.4, 1.45, 1.6], rotation_deg: [0, 90, 0], texture: "package:miniworld/meshes/medkit.png", collide: false}
  - {mesh: ../meshes/cylinder.obj, position: [0, 2.62, 0.6], scale: [1.2, 0.06, 0.3], collide: false, color: [0.98, 0.98, 0.98]}
