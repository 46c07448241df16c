# living_snug: a small TV snug of 4.2 x 3.6 m, ceiling 2.45 m, written by hand (sealed test room:
# experiments/generalisation/rooms-third/README.md). A lilac corner sofa of boxes fills the
# south-west corner (seat 0.42 m); a low coffee table turned 10° stands in its L; a low media unit
# with the TV on the forest green north wall; a desk on the east wall with its chair turned out,
# leaving a passage of 0.73 m to the coffee table; a bookcase, a floor lamp, a low footstool
# turned 30° and a radiator.
# x: -2.1 (west) .. 2.1 (east), z: -1.8 (north) .. 1.8 (south).
name: living_snug
category: living_room
floor_height: 0.0
start: [0.55, -0.65]
bounds: [-2.1, -1.8, 2.1, 1.8]
light: {direction: [0.3, -1.0, -0.2], ambient: 0.42}
cull_back_faces: false
objects:
  # shell: slate blue carpet, a forest green north wall, oatmeal walls
  - {mesh: floor.obj, collide: false, texture: ../../rooms/textures/carpet.png, color: [0.5, 0.55, 0.62]}
  - {mesh: floor.obj, position: [0, 2.45, 0], rotation_deg: [180, 0, 0], collide: false, color: [0.96, 0.95, 0.92]}
  - {mesh: wall_w.obj, position: [0, 0, -1.8], color: [0.22, 0.36, 0.3]}
  - {mesh: wall_w.obj, position: [0, 0, 1.8], rotation_deg: [0, 180, 0], color: [0.88, 0.84, 0.76]}
  - {mesh: wall_d.obj, position: [-2.1, 0, 0], rotation_deg: [0, 90, 0], color: [0.87, 0.83, 0.75]}
  - {mesh: wall_d.obj, position: [2.1, 0, 0], rotation_deg: [0, 270, 0], color: [0.88, 0.84, 0.76]}
  - {mesh: ../../../../scenes/bedroom/meshes/window_1.obj, position: [-2.04, 0.05, 0.1], rotation_deg: [0, 90, 0], collide: false}
  - {mesh: ../../../../scenes/bedroom/meshes/door.obj, position: [1.4, 0, -1.76], collide: false, color: [0.93, 0.92, 0.88]}

  # the corner sofa: south and west seats, backs, arms, cushions
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.925, 0, 1.36], scale: [2.35, 0.42, 0.88], texture: ../../rooms/textures/carpet.png, color: [0.6, 0.56, 0.66]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.925, 0, 1.7], scale: [2.35, 0.8, 0.2], texture: ../../rooms/textures/carpet.png, color: [0.6, 0.56, 0.66]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.66, 0, 0.235], scale: [0.88, 0.42, 1.37], texture: ../../rooms/textures/carpet.png, color: [0.6, 0.56, 0.66]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-2, 0, 0.235], scale: [0.2, 0.8, 1.37], texture: ../../rooms/textures/carpet.png, color: [0.6, 0.56, 0.66]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.32, 0, 1.36], scale: [0.14, 0.6, 0.88], texture: ../../rooms/textures/carpet.png, color: [0.55, 0.51, 0.61]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.66, 0, -0.52], scale: [0.88, 0.6, 0.14], texture: ../../rooms/textures/carpet.png, color: [0.55, 0.51, 0.61]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.1, 0.42, 1.52], rotation_deg: [-15, 10, 0], scale: [0.42, 0.4, 0.12], collide: false, color: [0.9, 0.5, 0.2]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.8, 0.42, 0.5], rotation_deg: [0, 80, -15], scale: [0.42, 0.4, 0.12], collide: false, color: [0.2, 0.55, 0.55]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.8, 0.42, 1.45], rotation_deg: [0, 45, 0], scale: [0.45, 0.42, 0.12], collide: false, texture: ../../rooms/textures/stripes.png, color: [0.9, 0.85, 0.7]}

  # in the sofa's L: a low coffee table turned 10° and a rug
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.4, 0, 0.25], rotation_deg: [0, 10, 0], scale: [0.9, 0.38, 0.5], texture: ../../rooms/textures/planks.png, color: [0.72, 0.55, 0.38]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.25, 0.38, 0.2], rotation_deg: [0, 35, 0], scale: [0.2, 0.03, 0.25], collide: false, color: [0.2, 0.2, 0.22]}
  - {mesh: ../../../../scenes/bedroom/meshes/rug.obj, align: floor_centre, position: [-0.45, 0, 0.3], scale: [0.8, 1, 0.9], collide: false, texture: ../../rooms/textures/stripes.png, color: [0.85, 0.78, 0.62]}

  # the north wall: a low media unit, the TV on it, a radiator
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.6, 0, -1.6], scale: [1.6, 0.4, 0.4], color: [0.16, 0.16, 0.17]}
  - {mesh: ../../../../scenes/living_room/meshes/tv.obj, align: floor_centre, position: [-0.6, 0.4, -1.66]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.15, 0.4, -1.6], scale: [0.15, 0.32, 0.3], collide: false, color: [0.85, 0.85, 0.85]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.2, 0.4, -1.6], scale: [0.3, 0.1, 0.3], collide: false, color: [0.25, 0.4, 0.7]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.65, 0.15, -1.75], scale: [0.7, 0.55, 0.08], texture: ../../rooms/textures/stripes.png, color: [0.9, 0.9, 0.9]}

  # the east wall: a desk and its chair turned out, a bookcase; a low footstool turned 30°
  - {mesh: ../../../../scenes/bedroom/meshes/desk.obj, align: floor_centre, position: [1.8, 0, -0.3], rotation_deg: [0, 270, 0], color: [0.92, 0.92, 0.9]}
  - {mesh: ../../../../scenes/bedroom/meshes/chair.obj, align: floor_centre, position: [1.12, 0, -0.2], rotation_deg: [0, 110, 0], color: [0.86, 0.32, 0.24]}
  - {mesh: ../../../../scenes/bedroom/meshes/table_lamp.obj, position: [1.9, 0.2, -0.65], color: [0.2, 0.2, 0.2]}
  - {mesh: ../../../../scenes/living_room/meshes/bookshelf.obj, align: floor_centre, position: [1.96, 0, 1.05], rotation_deg: [0, 270, 0], color: [0.22, 0.36, 0.3]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.15, 0, 1.4], rotation_deg: [0, 30, 0], scale: [0.45, 0.34, 0.4], texture: ../../rooms/textures/carpet.png, color: [0.8, 0.55, 0.3]}

  # a floor lamp in the north-west corner, pictures, the ceiling light
  - {mesh: ../../../../scenes/living_room/meshes/floor_lamp.obj, align: floor_centre, position: [-1.85, 0, -1.55], color: [0.2, 0.2, 0.2]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [0.2, 1.35, 1.79], rotation_deg: [0, 180, 0], scale: [0.5, 0.5, 1], collide: false, texture: ../../rooms/textures/checker.png, color: [0.9, 0.75, 0.3]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [-0.5, 1.25, 1.79], rotation_deg: [0, 180, 0], scale: [0.7, 0.5, 1], collide: false, texture: ../../rooms/textures/parquet.png, color: [0.5, 0.6, 0.8]}
  - {mesh: ../../../../scenes/living_room/meshes/painting_4.obj, position: [2.09, 0, -0.4], rotation_deg: [0, 270, 0], collide: false}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [0, 2.3, 0], scale: [0.45, 0.15, 0.45], collide: false, color: [0.95, 0.9, 0.8]}
