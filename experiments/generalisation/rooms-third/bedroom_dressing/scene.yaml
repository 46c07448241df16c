# bedroom_dressing: a main bedroom of 5.0 x 4.4 m, ceiling 2.7 m, written by hand (sealed test
# room: experiments/generalisation/rooms-third/README.md). A bed wall 1.6 m high stands free across
# the room with the bed's head against it; behind it a dressing area of walnut wardrobes on the
# north wall, reached round either end of the bed wall through a passage of 0.65 m, with a shoe
# bench and a dressing table at its ends. Nightstands either side of the bed, a chest of drawers
# on the west wall, an ochre chaise turned 20° in the south-east corner, a long mirror leaning
# at an angle in the south-west corner, a laundry basket and a plant.
# x: -2.5 (west) .. 2.5 (east), z: -2.2 (north) .. 2.2 (south).
name: bedroom_dressing
category: bedroom
floor_height: 0.0
start: [1.8, 0.0]
bounds: [-2.5, -2.2, 2.5, 2.2]
light: {direction: [0.2, -1.0, 0.3], ambient: 0.4}
cull_back_faces: false
objects:
  # shell: grey-washed oak boards, a dusky blue north wall, pale stone walls
  - {mesh: floor.obj, collide: false, texture: ../../rooms/textures/planks.png, color: [0.7, 0.68, 0.64]}
  - {mesh: floor.obj, position: [0, 2.7, 0], rotation_deg: [180, 0, 0], collide: false, color: [0.97, 0.96, 0.95]}
  - {mesh: wall_w.obj, position: [0, 0, -2.2], color: [0.48, 0.56, 0.68]}
  - {mesh: wall_w.obj, position: [0, 0, 2.2], rotation_deg: [0, 180, 0], color: [0.9, 0.88, 0.83]}
  - {mesh: wall_d.obj, position: [-2.5, 0, 0], rotation_deg: [0, 90, 0], color: [0.89, 0.87, 0.82]}
  - {mesh: wall_d.obj, position: [2.5, 0, 0], rotation_deg: [0, 270, 0], color: [0.9, 0.88, 0.83]}
  - {mesh: ../../../../scenes/bedroom/meshes/window_1.obj, position: [0, 0, 2.14], rotation_deg: [0, 180, 0], collide: false}
  - {mesh: ../../../../scenes/bedroom/meshes/window_2.obj, position: [-2.44, 0, -0.5], rotation_deg: [0, 90, 0], collide: false}
  - {mesh: ../../../../scenes/kitchen/meshes/door.obj, position: [2.46, 0, 0.3], rotation_deg: [0, 270, 0], collide: false}

  # the bed wall standing free: wall, cap, an emerald upholstered headboard panel, two wall lights
  - {mesh: ../../rooms/meshes/box.obj, position: [0, 0, -0.89], scale: [2.6, 1.6, 0.12], color: [0.48, 0.56, 0.68]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0, 1.6, -0.89], scale: [2.64, 0.04, 0.16], texture: ../../rooms/textures/planks.png, color: [0.42, 0.3, 0.22]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0, 0.3, -0.8], scale: [1.9, 0.95, 0.06], texture: ../../rooms/textures/stripes.png, color: [0.15, 0.42, 0.32]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-1.1, 1.3, -0.8], scale: [0.14, 0.16, 0.14], collide: false, color: [0.9, 0.75, 0.4]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [1.1, 1.3, -0.8], scale: [0.14, 0.16, 0.14], collide: false, color: [0.9, 0.75, 0.4]}

  # the bed (widened), a mustard throw, nightstands and lamps, a rug
  - {mesh: ../../../../scenes/bedroom/meshes/bed.obj, align: floor_centre, position: [0, 0, 0.21], scale: [1.1, 1, 1], color: [0.93, 0.93, 0.92]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0, 0.56, 0.9], scale: [1.85, 0.04, 0.55], collide: false, texture: ../../rooms/textures/carpet.png, color: [0.85, 0.65, 0.2]}
  - {mesh: ../../../../scenes/bedroom/meshes/nightstand.obj, align: floor_centre, position: [-1.15, 0, -0.58], color: [0.42, 0.3, 0.22]}
  - {mesh: ../../../../scenes/bedroom/meshes/nightstand.obj, align: floor_centre, position: [1.15, 0, -0.58], color: [0.42, 0.3, 0.22]}
  - {mesh: ../../../../scenes/bedroom/meshes/table_lamp.obj, position: [-1.15, 0, -0.6], color: [0.95, 0.93, 0.88]}
  - {mesh: ../../../../scenes/bedroom/meshes/rug.obj, align: floor_centre, position: [0, 0, 0.5], rotation_deg: [0, 90, 0], scale: [1, 1, 1.6], collide: false, texture: ../../rooms/textures/carpet.png, color: [0.75, 0.72, 0.78]}

  # the dressing area behind the bed wall: two walnut wardrobes, a shoe bench, a dressing table and mirror
  - {mesh: ../../../../scenes/bedroom/meshes/wardrobe.obj, align: floor_centre, position: [-0.88, 0, -1.9], rotation_deg: [0, 180, 0], color: [0.42, 0.3, 0.22]}
  - {mesh: ../../../../scenes/bedroom/meshes/wardrobe.obj, align: floor_centre, position: [0.88, 0, -1.9], rotation_deg: [0, 180, 0], color: [0.42, 0.3, 0.22]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-2.22, 0, -1.85], scale: [0.5, 0.42, 0.6], texture: ../../rooms/textures/planks.png, color: [0.42, 0.3, 0.22]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-2.22, 0.42, -1.8], scale: [0.44, 0.06, 0.5], collide: false, color: [0.3, 0.3, 0.32]}
  - {mesh: ../../rooms/meshes/box.obj, position: [2.27, 0, -1.75], scale: [0.45, 0.76, 0.7], color: [0.93, 0.92, 0.9]}
  - {mesh: ../../../../scenes/bedroom/meshes/mirror.obj, position: [2.49, 0, -1.75], rotation_deg: [0, 270, 0]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [2.2, 0.76, -1.95], scale: [0.12, 0.1, 0.12], collide: false, color: [0.8, 0.4, 0.5]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [0, 2.55, -1.55], scale: [0.3, 0.1, 0.3], collide: false, color: [0.98, 0.98, 0.95]}

  # the west wall: a chest of drawers and mirror; the south-west corner: a long mirror leaning at an angle
  - {mesh: ../../../../scenes/bedroom/meshes/dresser.obj, align: floor_centre, position: [-2.26, 0, 0.65], rotation_deg: [0, 90, 0], color: [0.93, 0.92, 0.9]}
  - {mesh: ../../../../scenes/bedroom/meshes/mirror.obj, position: [-2.49, 0, 0.65], rotation_deg: [0, 90, 0]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-2.05, 0, 1.75], rotation_deg: [-8, 40, 0], scale: [0.55, 1.7, 0.05], color: [0.75, 0.62, 0.35]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [-2.033, 0.06, 1.77], rotation_deg: [-8, 40, 0], scale: [0.45, 1.55, 1], collide: false, color: [0.72, 0.8, 0.85]}
  - {mesh: ../../../../scenes/bathroom/meshes/laundry_basket.obj, align: floor_centre, position: [-1.3, 0, 1.95], color: [0.85, 0.8, 0.7]}

  # the south-east corner: an ochre chaise turned 20° with a cushion; a plant under the west window
  - {mesh: ../../rooms/meshes/box.obj, position: [1.75, 0, 1.45], rotation_deg: [0, 20, 0], scale: [0.6, 0.42, 1.35], texture: ../../rooms/textures/carpet.png, color: [0.78, 0.55, 0.2]}
  - {mesh: ../../rooms/meshes/box.obj, position: [2.0, 0.42, 1.36], rotation_deg: [0, 20, 0], scale: [0.12, 0.35, 1.0], texture: ../../rooms/textures/carpet.png, color: [0.78, 0.55, 0.2]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.6, 0.42, 0.95], rotation_deg: [0, 20, 0], scale: [0.45, 0.25, 0.15], collide: false, color: [0.93, 0.92, 0.9]}
  - {mesh: ../../../../scenes/living_room/meshes/plant_1.obj, align: floor_centre, position: [-2.25, 0, -0.2]}

  # pictures, the ceiling lamp
  - {mesh: ../../../../scenes/bedroom/meshes/painting_2.obj, position: [0, -0.1, -0.955], rotation_deg: [0, 180, 0], collide: false}
  - {mesh: ../../rooms/meshes/plane.obj, position: [-1.0, 1.25, 2.19], rotation_deg: [0, 180, 0], scale: [0.6, 0.8, 1], collide: false, texture: ../../rooms/textures/parquet.png, color: [0.65, 0.45, 0.6]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [0, 2.5, 0.5], scale: [0.6, 0.2, 0.6], collide: false, color: [0.95, 0.92, 0.85]}
