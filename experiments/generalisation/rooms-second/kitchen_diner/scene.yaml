# kitchen_diner: a kitchen-diner of 6.2 x 3.8 m, ceiling 2.7 m, written by hand (sealed test room:
# experiments/generalisation/rooms-second/README.md). Charcoal counters run the length of the west
# wall; a peninsula with a breakfast bar juts out from the north wall and leaves a working aisle of
# 0.75 m between it and the counters. In the dining half a table on legs stands turned 20°, a low
# backless bench on one side and three chairs on the other; a sideboard, a plant, a dog's bed.
# x: -3.1 (west) .. 3.1 (east), z: -1.9 (north) .. 1.9 (south).
name: kitchen_diner
category: kitchen
floor_height: 0.0
start: [-0.3, 0.9]
bounds: [-3.1, -1.9, 3.1, 1.9]
light: {direction: [-0.3, -1.0, -0.35], ambient: 0.38}
cull_back_faces: false
objects:
  # shell: slate grey floor tiles, off-white walls, a plum wall at the dining end
  - {mesh: floor.obj, collide: false, texture: ../../rooms/textures/tiles.png, color: [0.45, 0.47, 0.5]}
  - {mesh: floor.obj, position: [0, 2.7, 0], rotation_deg: [180, 0, 0], collide: false, color: [0.95, 0.95, 0.93]}
  - {mesh: wall_w.obj, position: [0, 0, -1.9], color: [0.93, 0.92, 0.88]}
  - {mesh: wall_w.obj, position: [0, 0, 1.9], rotation_deg: [0, 180, 0], color: [0.92, 0.91, 0.87]}
  - {mesh: wall_d.obj, position: [-3.1, 0, 0], rotation_deg: [0, 90, 0], texture: ../../rooms/textures/tiles.png, color: [0.86, 0.9, 0.92]}
  - {mesh: wall_d.obj, position: [3.1, 0, 0], rotation_deg: [0, 270, 0], color: [0.5, 0.3, 0.42]}
  - {mesh: ../../../../scenes/kitchen/meshes/window_2.obj, position: [-3.04, 0, -1.2], rotation_deg: [0, 90, 0], collide: false}
  - {mesh: ../../../../scenes/living_room/meshes/window.obj, position: [0.9, 0, -1.84], collide: false}
  - {mesh: ../../../../scenes/kitchen/meshes/door.obj, position: [-0.3, 0, 1.86], rotation_deg: [0, 180, 0], collide: false}

  # west run, against x = -3.1, facing east: sink, dishwasher, units, stove, units, tall fridge
  - {mesh: ../../rooms/meshes/box.obj, position: [-2.8, 0, -1.75], scale: [0.6, 0.87, 0.3], color: [0.25, 0.26, 0.28]}
  - {mesh: ../../../../scenes/kitchen/meshes/sink_unit.obj, align: floor_centre, position: [-2.79, 0, -1.2], rotation_deg: [0, 90, 0], color: [0.25, 0.26, 0.28]}
  - {mesh: ../../../../scenes/kitchen/meshes/dishwasher.obj, align: floor_centre, position: [-2.79, 0, -0.49], rotation_deg: [0, 90, 0]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-2.8, 0, 0.0], scale: [0.6, 0.87, 0.4], color: [0.25, 0.26, 0.28]}
  - {mesh: ../../../../scenes/kitchen/meshes/stove.obj, align: floor_centre, position: [-2.79, 0, 0.5], rotation_deg: [0, 90, 0]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-2.8, 0, 0.96], scale: [0.6, 0.87, 0.32], color: [0.25, 0.26, 0.28]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-2.79, 0.87, -0.3], scale: [0.64, 0.04, 2.8], texture: ../../rooms/textures/planks.png, color: [0.82, 0.68, 0.5]}
  - {mesh: ../../../../scenes/kitchen/meshes/fridge.obj, align: floor_centre, position: [-2.74, 0, 1.47], rotation_deg: [0, 90, 0], color: [0.8, 0.8, 0.82]}
  - {mesh: ../../../../scenes/kitchen/meshes/range_hood.obj, align: floor_centre, position: [-2.85, 1.6, 0.5], rotation_deg: [0, 90, 0], color: [0.2, 0.2, 0.2]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-2.92, 1.5, -0.55], scale: [0.35, 0.7, 1.2], color: [0.25, 0.26, 0.28]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-2.92, 1.5, 0.98], scale: [0.35, 0.7, 0.36], color: [0.25, 0.26, 0.28]}

  # the peninsula from the north wall, its breakfast bar overhanging east, two stools
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.3, 0, -1.1], scale: [0.9, 0.87, 1.6], color: [0.25, 0.26, 0.28]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.22, 0.87, -1.08], scale: [1.14, 0.04, 1.66], texture: ../../rooms/textures/planks.png, color: [0.82, 0.68, 0.5]}
  - {mesh: ../../../../scenes/kitchen/meshes/stool.obj, align: floor_centre, position: [-0.5, 0, -1.45], color: [0.85, 0.55, 0.2]}
  - {mesh: ../../../../scenes/kitchen/meshes/stool.obj, align: floor_centre, position: [-0.5, 0, -0.75], color: [0.85, 0.55, 0.2]}
  - {mesh: ../../../../scenes/kitchen/meshes/trash_bin.obj, align: floor_centre, position: [-2.25, 0, -1.72], color: [0.75, 0.2, 0.2]}

  # the dining table on four legs, turned 20°: a backless bench on its north side, three chairs south
  - {mesh: ../../rooms/meshes/box.obj, position: [1.2, 0.72, 0.1], rotation_deg: [0, 20, 0], scale: [1.8, 0.04, 0.9], texture: ../../rooms/textures/planks.png, color: [0.6, 0.42, 0.3]}
  - {mesh: ../../rooms/meshes/box.obj, position: [2.1, 0, 0.18], rotation_deg: [0, 20, 0], scale: [0.06, 0.72, 0.06], color: [0.35, 0.25, 0.18]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.56, 0, 0.74], rotation_deg: [0, 20, 0], scale: [0.06, 0.72, 0.06], color: [0.35, 0.25, 0.18]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.84, 0, -0.54], rotation_deg: [0, 20, 0], scale: [0.06, 0.72, 0.06], color: [0.35, 0.25, 0.18]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.3, 0, 0.02], rotation_deg: [0, 20, 0], scale: [0.06, 0.72, 0.06], color: [0.35, 0.25, 0.18]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.94, 0, -0.6], rotation_deg: [0, 20, 0], scale: [1.6, 0.44, 0.36], texture: ../../rooms/textures/planks.png, color: [0.6, 0.42, 0.3]}
  - {mesh: ../../../../scenes/kitchen/meshes/chair.obj, align: floor_centre, position: [0.88, 0, 0.98], rotation_deg: [0, 200, 0], color: [0.3, 0.45, 0.4]}
  - {mesh: ../../../../scenes/kitchen/meshes/chair.obj, align: floor_centre, position: [1.45, 0, 0.78], rotation_deg: [0, 200, 0], color: [0.3, 0.45, 0.4]}
  - {mesh: ../../../../scenes/kitchen/meshes/chair.obj, align: floor_centre, position: [2.01, 0, 0.57], rotation_deg: [0, 200, 0], color: [0.3, 0.45, 0.4]}

  # along the walls: a sideboard under the window, a plant, a dog's bed in the south-east corner
  - {mesh: ../../../../scenes/living_room/meshes/sideboard.obj, align: floor_centre, position: [2.3, 0, -1.66], color: [0.9, 0.86, 0.78]}
  - {mesh: ../../../../scenes/living_room/meshes/plant_1.obj, align: floor_centre, position: [2.85, 0, -1.65]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [2.6, 0, 1.45], scale: [0.75, 0.18, 0.6], texture: ../../rooms/textures/carpet.png, color: [0.55, 0.35, 0.25]}
  - {mesh: ../../../../scenes/living_room/meshes/plant_3.obj, align: floor_centre, position: [0.5, 0, 1.65]}

  # pendant lamps and pictures
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [0.9, 1.75, 0.2], scale: [0.32, 0.22, 0.32], collide: false, color: [0.12, 0.12, 0.12]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [1.5, 1.75, 0.0], scale: [0.32, 0.22, 0.32], collide: false, color: [0.12, 0.12, 0.12]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-2.0, 2.6, -0.3], scale: [0.6, 0.08, 0.6], collide: false, color: [0.98, 0.98, 0.95]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [3.09, 1.15, 0.2], rotation_deg: [0, 270, 0], scale: [1.3, 0.8, 1], collide: false, texture: ../../rooms/textures/stripes.png, color: [0.95, 0.8, 0.4]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [1.6, 1.3, 1.89], rotation_deg: [0, 180, 0], scale: [0.5, 0.5, 1], collide: false, texture: ../../rooms/textures/checker.png, color: [0.4, 0.6, 0.85]}
