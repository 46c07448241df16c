# living_lshape: a living room of 7.0 x 6.0 m, ceiling 2.7 m, written by hand (sealed test room:
# experiments/generalisation/rooms/README.md). Two teal sofas make an L in the north-west corner
# round a coffee table and a rug, facing a TV on the north wall; a round table with three chairs,
# an upright piano and two bookshelves fill the east half. An armchair stands free, turned 280°.
# x: -3.5 (west) .. 3.5 (east), z: -3.0 (north) .. 3.0 (south).
name: living_lshape
category: living_room
floor_height: 0.0
start: [0.3, 1.5]
bounds: [-3.5, -3.0, 3.5, 3.0]
light: {direction: [0.4, -1.0, -0.3], ambient: 0.36}
cull_back_faces: false
objects:
  # shell: walnut planks, a deep blue west wall, a striped north wall, cream elsewhere
  - {mesh: floor.obj, collide: false, texture: ../textures/planks.png, color: [0.55, 0.38, 0.26]}
  - {mesh: floor.obj, position: [0, 2.7, 0], rotation_deg: [180, 0, 0], collide: false, color: [0.96, 0.95, 0.92]}
  - {mesh: wall_w.obj, position: [0, 0, -3.0], texture: ../textures/stripes.png, color: [0.92, 0.84, 0.7]}
  - {mesh: wall_w.obj, position: [0, 0, 3.0], rotation_deg: [0, 180, 0], color: [0.93, 0.9, 0.8]}
  - {mesh: wall_d.obj, position: [-3.5, 0, 0], rotation_deg: [0, 90, 0], color: [0.2, 0.28, 0.5]}
  - {mesh: wall_d.obj, position: [3.5, 0, 0], rotation_deg: [0, 270, 0], color: [0.93, 0.9, 0.8]}
  - {mesh: ../../../../scenes/living_room/meshes/window.obj, position: [-0.4, 0, 2.94], rotation_deg: [0, 180, 0], collide: false}
  - {mesh: ../../../../scenes/living_room/meshes/window.obj, position: [3.44, 0, 1.3], rotation_deg: [0, 270, 0], collide: false}
  - {mesh: ../../../../scenes/living_room/meshes/door.obj, position: [2.6, 0, -2.96], collide: false}

  # the L of sofas, the coffee table and the rug, facing the TV
  - {mesh: ../../../../scenes/living_room/meshes/sofa.obj, align: floor_centre, position: [-3.0, 0, -0.94], rotation_deg: [0, 90, 0], color: [0.25, 0.55, 0.55]}
  - {mesh: ../../../../scenes/living_room/meshes/sofa.obj, align: floor_centre, position: [-1.48, 0, 0.58], rotation_deg: [0, 180, 0], color: [0.25, 0.55, 0.55]}
  - {mesh: ../../../../scenes/living_room/meshes/coffee_table.obj, align: floor_centre, position: [-1.5, 0, -1.0]}
  - {mesh: ../meshes/box.obj, position: [-1.6, 0, -0.9], scale: [2.6, 0.01, 2.2], collide: false, texture: ../textures/carpet.png, color: [0.75, 0.25, 0.22]}
  - {mesh: ../../../../scenes/living_room/meshes/tv_stand.obj, align: floor_centre, position: [-1.5, 0, -2.78]}
  - {mesh: ../../../../scenes/living_room/meshes/tv.obj, position: [-1.5, 0, -2.8]}
  - {mesh: ../../../../scenes/living_room/meshes/armchair.obj, align: floor_centre, position: [0.3, 0, -1.3], rotation_deg: [0, 280, 0], color: [0.85, 0.62, 0.2]}
  - {mesh: ../../../../scenes/living_room/meshes/floor_lamp.obj, align: floor_centre, position: [0.9, 0, -2.55]}

  # east half: round table with chairs, bookshelves, the piano and its bench
  - {mesh: ../meshes/cylinder.obj, position: [1.6, 0, 0.6], scale: [1.0, 0.74, 1.0], texture: ../textures/planks.png, color: [0.7, 0.5, 0.32]}
  - {mesh: ../../../../scenes/bedroom/meshes/chair.obj, align: floor_centre, position: [1.6, 0, -0.15]}
  - {mesh: ../../../../scenes/bedroom/meshes/chair.obj, align: floor_centre, position: [2.38, 0, 0.6], rotation_deg: [0, 270, 0]}
  - {mesh: ../../../../scenes/bedroom/meshes/chair.obj, align: floor_centre, position: [1.6, 0, 1.38], rotation_deg: [0, 180, 0]}
  - {mesh: ../../../../scenes/living_room/meshes/bookshelf.obj, align: floor_centre, position: [3.35, 0, -1.6], rotation_deg: [0, 270, 0]}
  - {mesh: ../../../../scenes/living_room/meshes/bookshelf.obj, align: floor_centre, position: [3.35, 0, -0.5], rotation_deg: [0, 270, 0]}
  - {mesh: ../meshes/box.obj, position: [1.8, 0, 2.68], scale: [1.5, 1.2, 0.6], color: [0.05, 0.05, 0.06]}
  - {mesh: ../meshes/box.obj, position: [1.8, 0.72, 2.31], scale: [1.3, 0.04, 0.16], color: [0.95, 0.95, 0.93]}
  - {mesh: ../meshes/box.obj, position: [1.8, 0, 2.02], scale: [0.8, 0.48, 0.35], color: [0.1, 0.08, 0.07]}

  # along the south wall: a sideboard and a plant
  - {mesh: ../../../../scenes/living_room/meshes/sideboard.obj, align: floor_centre, position: [-2.2, 0, 2.74], rotation_deg: [0, 180, 0]}
  - {mesh: ../../../../scenes/living_room/meshes/plant_1.obj, align: floor_centre, position: [-3.15, 0, 2.65]}
  - {mesh: ../../../../scenes/living_room/meshes/plant_3.obj, align: floor_centre, position: [0.9, 0, 2.7]}

  # pictures and lamps
  - {mesh: ../meshes/plane.obj, position: [-3.49, 1.3, -0.94], rotation_deg: [0, 90, 0], scale: [1.4, 0.8, 1], collide: false, texture: ../textures/checker.png, color: [0.95, 0.8, 0.3]}
  - {mesh: ../meshes/plane.obj, position: [-2.2, 1.3, 2.99], rotation_deg: [0, 180, 0], scale: [0.7, 0.9, 1], collide: false, texture: ../textures/parquet.png, color: [0.5, 0.7, 0.9]}
  - {mesh: ../meshes/cylinder.obj, position: [-1.5, 2.55, -0.9], scale: [0.5, 0.15, 0.5], collide: false, color: [0.98, 0.95, 0.85]}
  - {mesh: ../meshes/cylinder.obj, position: [1.6, 2.55, 0.6], scale: [0.4, 0.15, 0.4], collide: false, color: [0.98, 0.95, 0.85]}
