# living_divided: a living room of 6.0 x 4.4 m, ceiling 2.6 m, written by hand (sealed test room:
# experiments/generalisation/rooms/README.md). A white room divider, 1.1 m high and 3 m long, splits
# it into a sitting half (west: sofa, armchairs, a TV on the divider) and a dining half (east: a long
# table with four chairs); the halves meet through two passages of 0.7 m at the divider's ends.
# x: -3.0 (west) .. 3.0 (east), z: -2.2 (north) .. 2.2 (south).
name: living_divided
category: living_room
floor_height: 0.0
start: [-0.7, 0.9]
bounds: [-3.0, -2.2, 3.0, 2.2]
light: {direction: [-0.2, -1.0, -0.45], ambient: 0.4}
cull_back_faces: false
objects:
  # shell: pale grey parquet, peach and olive walls
  - {mesh: floor.obj, collide: false, texture: ../textures/parquet.png, color: [0.86, 0.86, 0.83]}
  - {mesh: floor.obj, position: [0, 2.6, 0], rotation_deg: [180, 0, 0], collide: false, color: [0.93, 0.93, 0.95]}
  - {mesh: wall_w.obj, position: [0, 0, -2.2], color: [0.95, 0.72, 0.6]}
  - {mesh: wall_w.obj, position: [0, 0, 2.2], rotation_deg: [0, 180, 0], color: [0.95, 0.74, 0.62]}
  - {mesh: wall_d.obj, position: [-3.0, 0, 0], rotation_deg: [0, 90, 0], color: [0.55, 0.56, 0.36]}
  - {mesh: wall_d.obj, position: [3.0, 0, 0], rotation_deg: [0, 270, 0], texture: ../textures/stripes.png, color: [0.62, 0.62, 0.42]}
  - {mesh: ../../../../scenes/kitchen/meshes/window_1.obj, position: [-1.5, 0, -2.14], collide: false}
  - {mesh: ../../../../scenes/kitchen/meshes/window_1.obj, position: [1.8, 0, -2.14], collide: false}
  - {mesh: ../../../../scenes/bathroom/meshes/door.obj, position: [-2.2, 0, 2.16], rotation_deg: [0, 180, 0], collide: false}

  # the divider, with the TV on its west side
  - {mesh: ../meshes/box.obj, position: [0.3, 0, 0], scale: [0.36, 1.1, 3.0], color: [0.96, 0.96, 0.94]}
  - {mesh: ../meshes/box.obj, position: [0.3, 1.1, 0], scale: [0.4, 0.03, 3.04], color: [0.45, 0.3, 0.2]}
  - {mesh: ../../../../scenes/living_room/meshes/tv.obj, position: [0.2, 0.62, 0], rotation_deg: [0, 270, 0]}
  - {mesh: ../../../../scenes/living_room/meshes/plant_3.obj, align: floor_centre, position: [0.3, 1.13, -1.2]}

  # the sitting half
  - {mesh: ../../../../scenes/living_room/meshes/sofa.obj, align: floor_centre, position: [-2.5, 0, 0], rotation_deg: [0, 90, 0], color: [0.62, 0.2, 0.3]}
  - {mesh: ../../../../scenes/living_room/meshes/coffee_table.obj, align: floor_centre, position: [-1.4, 0, 0], rotation_deg: [0, 90, 0]}
  - {mesh: ../meshes/box.obj, position: [-1.45, 0, 0], scale: [1.8, 0.01, 2.3], collide: false, texture: ../textures/carpet.png, color: [0.35, 0.4, 0.45]}
  - {mesh: ../../../../scenes/living_room/meshes/armchair.obj, align: floor_centre, position: [-1.35, 0, -1.5], color: [0.3, 0.3, 0.32]}
  - {mesh: ../../../../scenes/living_room/meshes/side_table.obj, align: floor_centre, position: [-2.65, 0, -1.75]}
  - {mesh: ../../../../scenes/living_room/meshes/table_lamp.obj, position: [-2.65, 0, -1.75]}
  - {mesh: ../../../../scenes/living_room/meshes/floor_lamp.obj, align: floor_centre, position: [-2.7, 0, 1.85]}

  # the dining half: long table, four chairs, a sideboard, a bookcase, a plant
  - {mesh: ../meshes/box.obj, position: [1.75, 0.71, 0], scale: [1.0, 0.04, 1.8], texture: ../textures/planks.png, color: [0.45, 0.3, 0.2]}
  - {mesh: ../meshes/box.obj, position: [1.35, 0, -0.8], scale: [0.06, 0.71, 0.06], color: [0.1, 0.1, 0.1]}
  - {mesh: ../meshes/box.obj, position: [2.15, 0, -0.8], scale: [0.06, 0.71, 0.06], color: [0.1, 0.1, 0.1]}
  - {mesh: ../meshes/box.obj, position: [1.35, 0, 0.8], scale: [0.06, 0.71, 0.06], color: [0.1, 0.1, 0.1]}
  - {mesh: ../meshes/box.obj, position: [2.15, 0, 0.8], scale: [0.06, 0.71, 0.06], color: [0.1, 0.1, 0.1]}
  - {mesh: ../../../../scenes/kitchen/meshes/chair.obj, align: floor_centre, position: [1.02, 0, -0.45], rotation_deg: [0, 90, 0], color: [0.9, 0.75, 0.2]}
  - {mesh: ../../../../scenes/kitchen/meshes/chair.obj, align: floor_centre, position: [1.02, 0, 0.45], rotation_deg: [0, 90, 0], color: [0.9, 0.75, 0.2]}
  - {mesh: ../../../../scenes/kitchen/meshes/chair.obj, align: floor_centre, position: [2.48, 0, -0.45], rotation_deg: [0, 270, 0], color: [0.9, 0.75, 0.2]}
  - {mesh: ../../../../scenes/kitchen/meshes/chair.obj, align: floor_centre, position: [2.48, 0, 0.45], rotation_deg: [0, 270, 0], color: [0.9, 0.75, 0.2]}
  - {mesh: ../../../../scenes/living_room/meshes/sideboard.obj, align: floor_centre, position: [1.9, 0, 1.95], rotation_deg: [0, 180, 0]}
  - {mesh: ../../../../scenes/living_room/meshes/bookshelf.obj, align: floor_centre, position: [2.85, 0, -1.45], rotation_deg: [0, 270, 0]}
  - {mesh: ../../../../scenes/living_room/meshes/plant_2.obj, align: floor_centre, position: [2.75, 0, 1.95]}

  # pictures and lamps
  - {mesh: ../meshes/plane.obj, position: [-2.99, 1.25, 0], rotation_deg: [0, 90, 0], scale: [1.2, 0.7, 1], collide: false, texture: ../textures/parquet.png, color: [0.9, 0.35, 0.2]}
  - {mesh: ../meshes/plane.obj, position: [1.9, 1.2, 2.19], rotation_deg: [0, 180, 0], scale: [0.9, 0.6, 1], collide: false, texture: ../textures/checker.png, color: [0.3, 0.6, 0.5]}
  - {mesh: ../meshes/cylinder.obj, position: [1.75, 1.8, 0], scale: [0.45, 0.2, 0.45], collide: false, color: [0.9, 0.2, 0.15]}
  - {mesh: ../meshes/cylinder.obj, position: [-1.45, 2.45, 0], scale: [0.5, 0.15, 0.5], collide: false, color: [0.98, 0.96, 0.9]}
