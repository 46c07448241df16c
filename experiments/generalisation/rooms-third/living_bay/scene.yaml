# living_bay: a sitting room of 6.0 x 5.0 m with a bay window of 3.2 m opening 0.6 m out of the
# north wall (splayed sides at 45°), ceiling 2.7 m, written by hand (sealed test room:
# experiments/generalisation/rooms-third/README.md). A wood burner on a slate hearth stands against
# the south wall; a rust sofa and a teal loveseat face each other across a low coffee table, with
# passages of 0.74 m on either side of it and 0.64 m behind the sofa; a window seat fills the bay,
# a pink armchair turned 35° and a floor lamp stand beside it; a round table on a pedestal with
# three chairs set round it at odd angles, a record cabinet, two bookcases, a plant.
# x: -3.0 (west) .. 3.0 (east), z: -3.1 (the bay's back) / -2.5 (north wall) .. 2.5 (south).
name: living_bay
category: living_room
floor_height: 0.0
start: [0.2, -0.8]
bounds: [-3.0, -3.1, 3.0, 2.5]
light: {direction: [0.25, -1.0, 0.4], ambient: 0.4}
cull_back_faces: false
objects:
  # shell: limed oak boards, warm white walls, a brick red chimney wall, soft green checks on the west wall
  - {mesh: floor.obj, position: [0, 0, -0.3], collide: false, texture: ../../rooms/textures/planks.png, color: [0.82, 0.76, 0.66]}
  - {mesh: floor.obj, position: [0, 2.7, -0.3], rotation_deg: [180, 0, 0], collide: false, color: [0.97, 0.96, 0.93]}
  - {mesh: wall_w.obj, position: [0, 0, -3.1], color: [0.94, 0.92, 0.88]}
  - {mesh: wall_w.obj, position: [0, 0, 2.5], rotation_deg: [0, 180, 0], color: [0.6, 0.3, 0.25]}
  - {mesh: wall_d.obj, position: [-3.0, 0, -0.3], rotation_deg: [0, 90, 0], texture: ../../rooms/textures/checker.png, color: [0.76, 0.84, 0.72]}
  - {mesh: wall_d.obj, position: [3.0, 0, -0.3], rotation_deg: [0, 270, 0], color: [0.93, 0.91, 0.87]}

  # the bay: the north wall either side of it, two splayed sides at 45°, three windows
  - {mesh: ../../rooms/meshes/box.obj, position: [-2.3, 0, -2.8], scale: [1.4, 2.7, 0.6], color: [0.94, 0.92, 0.88]}
  - {mesh: ../../rooms/meshes/box.obj, position: [2.3, 0, -2.8], scale: [1.4, 2.7, 0.6], color: [0.94, 0.92, 0.88]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.406, 0, -2.906], rotation_deg: [0, 45, 0], scale: [0.86, 2.7, 0.3], color: [0.94, 0.92, 0.88]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.406, 0, -2.906], rotation_deg: [0, 315, 0], scale: [0.86, 2.7, 0.3], color: [0.94, 0.92, 0.88]}
  - {mesh: ../../../../scenes/living_room/meshes/window.obj, position: [0, 0, -3.04], collide: false}
  - {mesh: ../../../../scenes/kitchen/meshes/window_2.obj, position: [-1.26, 0, -2.76], rotation_deg: [0, 45, 0], collide: false}
  - {mesh: ../../../../scenes/kitchen/meshes/window_2.obj, position: [1.26, 0, -2.76], rotation_deg: [0, 315, 0], collide: false}

  # the window seat in the bay: base, navy striped cushion, two cushions at the back
  - {mesh: ../../rooms/meshes/box.obj, position: [0, 0, -2.86], scale: [2.0, 0.38, 0.48], texture: ../../rooms/textures/planks.png, color: [0.93, 0.92, 0.9]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0, 0.38, -2.86], scale: [1.96, 0.08, 0.46], texture: ../../rooms/textures/stripes.png, color: [0.3, 0.36, 0.6]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.55, 0.46, -3.0], rotation_deg: [15, 0, 0], scale: [0.4, 0.35, 0.1], collide: false, color: [0.92, 0.7, 0.3]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.5, 0.46, -3.0], rotation_deg: [15, 0, 0], scale: [0.4, 0.35, 0.1], collide: false, color: [0.82, 0.6, 0.6]}

  # by the bay: a pink armchair turned 35°, a floor lamp, a side table and lamp
  - {mesh: ../../../../scenes/living_room/meshes/armchair.obj, align: floor_centre, position: [-2.25, 0, -1.75], rotation_deg: [0, 35, 0], color: [0.82, 0.6, 0.6]}
  - {mesh: ../../../../scenes/living_room/meshes/floor_lamp.obj, align: floor_centre, position: [-2.7, 0, -2.25], color: [0.75, 0.6, 0.3]}
  - {mesh: ../../../../scenes/living_room/meshes/side_table.obj, align: floor_centre, position: [-1.45, 0, -2.18], color: [0.4, 0.28, 0.2]}
  - {mesh: ../../../../scenes/living_room/meshes/table_lamp.obj, position: [-1.45, 0, -2.18], color: [0.9, 0.85, 0.7]}

  # the wood burner on its slate hearth against the south wall, its flue to the ceiling
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.4, 0, 2.15], scale: [1.2, 0.04, 0.7], collide: false, texture: ../../rooms/textures/tiles.png, color: [0.28, 0.3, 0.32]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.4, 0.04, 2.22], scale: [0.5, 0.62, 0.44], color: [0.1, 0.1, 0.11]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [-0.4, 0.16, 1.995], rotation_deg: [0, 180, 0], scale: [0.3, 0.3, 1], collide: false, color: [0.95, 0.5, 0.15]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-0.4, 0.66, 2.28], scale: [0.15, 2.04, 0.15], color: [0.1, 0.1, 0.11]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [0.25, 0.04, 2.25], scale: [0.36, 0.34, 0.36], texture: ../../rooms/textures/carpet.png, color: [0.55, 0.42, 0.28]}

  # the sofa and loveseat facing each other across a low coffee table, a rug
  - {mesh: ../../../../scenes/living_room/meshes/sofa.obj, align: floor_centre, position: [-1.9, 0, 1.1], rotation_deg: [0, 90, 0], color: [0.62, 0.3, 0.18]}
  - {mesh: ../../../../scenes/living_room/meshes/sofa.obj, align: floor_centre, position: [1.1, 0, 1.1], rotation_deg: [0, 270, 0], scale: [0.7, 1, 1], color: [0.18, 0.45, 0.48]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.4, 0, 1.1], scale: [0.6, 0.38, 1.1], texture: ../../rooms/textures/planks.png, color: [0.4, 0.28, 0.2]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.5, 0.38, 0.9], rotation_deg: [0, 20, 0], scale: [0.25, 0.04, 0.3], collide: false, color: [0.85, 0.3, 0.3]}
  - {mesh: ../../../../scenes/living_room/meshes/rug.obj, align: floor_centre, position: [-0.4, 0, 1.1], rotation_deg: [0, 90, 0], scale: [0.8, 1, 0.9], collide: false, texture: ../../rooms/textures/carpet.png, color: [0.8, 0.72, 0.55]}

  # the round table on a pedestal and three chairs round it at odd angles
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [1.7, 0.72, -1.2], scale: [1.1, 0.04, 1.1], texture: ../../rooms/textures/planks.png, color: [0.5, 0.32, 0.22]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [1.7, 0, -1.2], scale: [0.14, 0.72, 0.14], color: [0.3, 0.2, 0.14]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [1.7, 0, -1.2], scale: [0.55, 0.04, 0.55], color: [0.3, 0.2, 0.14]}
  - {mesh: ../../../../scenes/kitchen/meshes/chair.obj, align: floor_centre, position: [1.97, 0, -0.47], rotation_deg: [0, 200, 0], color: [0.15, 0.15, 0.15]}
  - {mesh: ../../../../scenes/kitchen/meshes/chair.obj, align: floor_centre, position: [2.2, 0, -1.8], rotation_deg: [0, 320, 0], color: [0.15, 0.15, 0.15]}
  - {mesh: ../../../../scenes/kitchen/meshes/chair.obj, align: floor_centre, position: [0.93, 0, -1.34], rotation_deg: [0, 80, 0], color: [0.15, 0.15, 0.15]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [1.7, 1.85, -1.2], scale: [0.45, 0.2, 0.45], collide: false, color: [0.96, 0.84, 0.58]}

  # the walls: a record cabinet (south), two bookcases and the door (east), a plant, pictures
  - {mesh: ../../../../scenes/living_room/meshes/sideboard.obj, align: floor_centre, position: [1.3, 0, 2.26], rotation_deg: [0, 180, 0], scale: [0.8, 1, 1], color: [0.32, 0.22, 0.16]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.3, 0.75, 2.26], scale: [0.38, 0.12, 0.34], collide: false, color: [0.12, 0.12, 0.12]}
  - {mesh: ../../../../scenes/living_room/meshes/bookshelf.obj, align: floor_centre, position: [2.85, 0, 0.0], rotation_deg: [0, 270, 0], color: [0.93, 0.92, 0.9]}
  - {mesh: ../../../../scenes/living_room/meshes/bookshelf.obj, align: floor_centre, position: [2.85, 0, 1.05], rotation_deg: [0, 270, 0], color: [0.93, 0.92, 0.9]}
  - {mesh: ../../../../scenes/living_room/meshes/door.obj, position: [2.96, 0, 2.0], rotation_deg: [0, 270, 0], collide: false}
  - {mesh: ../../../../scenes/living_room/meshes/plant_1.obj, align: floor_centre, position: [2.7, 0, -2.22]}
  - {mesh: ../../../../scenes/living_room/meshes/painting_2.obj, position: [-1.75, 0.1, 2.49], rotation_deg: [0, 180, 0], collide: false}
  - {mesh: ../../../../scenes/bedroom/meshes/painting_3.obj, position: [-2.99, 0, 1.1], rotation_deg: [0, 90, 0], collide: false}
  - {mesh: ../../rooms/meshes/plane.obj, position: [2.99, 1.3, -1.3], rotation_deg: [0, 270, 0], scale: [0.7, 0.9, 1], collide: false, texture: ../../rooms/textures/parquet.png, color: [0.35, 0.45, 0.65]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-0.4, 2.62, -0.5], scale: [0.4, 0.08, 0.4], collide: false, color: [0.98, 0.98, 0.95]}
