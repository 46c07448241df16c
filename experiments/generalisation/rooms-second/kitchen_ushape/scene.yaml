# kitchen_ushape: a kitchen of 4.2 x 4.6 m, ceiling 2.55 m, written by hand (sealed test room:
# experiments/generalisation/rooms-second/README.md). Sage green counters run round three sides of
# the north half in a U (sink under the window, stove on the west arm, a tall larder closing the east
# arm); a butcher's trolley on legs stands free in the U, turned 15°; the south half holds a bench
# on the south wall with a table on legs and two chairs, the fridge at the end of the west arm.
# x: -2.1 (west) .. 2.1 (east), z: -2.3 (north) .. 2.3 (south).
name: kitchen_ushape
category: kitchen
floor_height: 0.0
start: [0.6, 0.5]
bounds: [-2.1, -2.3, 2.1, 2.3]
light: {direction: [0.35, -1.0, -0.3], ambient: 0.4}
cull_back_faces: false
objects:
  # shell: terracotta floor tiles, a cream north wall of tiles, butter yellow and grey-blue paint
  - {mesh: floor.obj, collide: false, texture: ../../rooms/textures/tiles.png, color: [0.8, 0.5, 0.38]}
  - {mesh: floor.obj, position: [0, 2.55, 0], rotation_deg: [180, 0, 0], collide: false, color: [0.96, 0.95, 0.9]}
  - {mesh: wall_w.obj, position: [0, 0, -2.3], texture: ../../rooms/textures/tiles.png, color: [0.95, 0.93, 0.84]}
  - {mesh: wall_w.obj, position: [0, 0, 2.3], rotation_deg: [0, 180, 0], color: [0.96, 0.88, 0.6]}
  - {mesh: wall_d.obj, position: [-2.1, 0, 0], rotation_deg: [0, 90, 0], color: [0.58, 0.64, 0.72]}
  - {mesh: wall_d.obj, position: [2.1, 0, 0], rotation_deg: [0, 270, 0], color: [0.97, 0.9, 0.62]}
  - {mesh: ../../../../scenes/kitchen/meshes/window_1.obj, position: [-0.39, 0.1, -2.24], collide: false}
  - {mesh: ../../../../scenes/kitchen/meshes/door.obj, position: [2.06, 0, 1.55], rotation_deg: [0, 270, 0], collide: false}

  # north run, against z = -2.3, facing south: corner units, sink under the window, dishwasher
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.8, 0, -2.0], scale: [0.6, 0.87, 0.6], color: [0.52, 0.62, 0.5]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.15, 0, -2.0], scale: [0.7, 0.87, 0.6], color: [0.52, 0.62, 0.5]}
  - {mesh: ../../../../scenes/kitchen/meshes/sink_unit.obj, align: floor_centre, position: [-0.39, 0, -1.99], color: [0.52, 0.62, 0.5]}
  - {mesh: ../../../../scenes/kitchen/meshes/dishwasher.obj, align: floor_centre, position: [0.32, 0, -1.99]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.06, 0, -2.0], scale: [0.88, 0.87, 0.6], color: [0.52, 0.62, 0.5]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.8, 0, -2.0], scale: [0.6, 0.87, 0.6], color: [0.52, 0.62, 0.5]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.45, 0.87, -1.99], scale: [1.3, 0.04, 0.64], texture: ../../rooms/textures/planks.png, color: [0.78, 0.58, 0.38]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.36, 0.87, -1.99], scale: [1.48, 0.04, 0.64], texture: ../../rooms/textures/planks.png, color: [0.78, 0.58, 0.38]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.36, 1.45, -2.12], scale: [1.48, 0.7, 0.35], color: [0.52, 0.62, 0.5]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.45, 1.45, -2.12], scale: [1.3, 0.7, 0.35], color: [0.52, 0.62, 0.5]}
  - {mesh: ../../../../scenes/kitchen/meshes/plant.obj, align: floor_centre, position: [0.9, 0.91, -2.05], scale: [0.7, 0.7, 0.7]}

  # west arm, against x = -2.1, facing east: a unit, the stove and its hood, a long unit, the fridge
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.8, 0, -1.5], scale: [0.6, 0.87, 0.4], color: [0.52, 0.62, 0.5]}
  - {mesh: ../../../../scenes/kitchen/meshes/stove.obj, align: floor_centre, position: [-1.79, 0, -1.0], rotation_deg: [0, 90, 0]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.8, 0, -0.2], scale: [0.6, 0.87, 1.0], color: [0.52, 0.62, 0.5]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.79, 0.87, -0.2], scale: [0.64, 0.04, 1.0], texture: ../../rooms/textures/planks.png, color: [0.78, 0.58, 0.38]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.79, 0.87, -1.5], scale: [0.64, 0.04, 0.4], texture: ../../rooms/textures/planks.png, color: [0.78, 0.58, 0.38]}
  - {mesh: ../../../../scenes/kitchen/meshes/range_hood.obj, align: floor_centre, position: [-1.85, 1.6, -1.0], rotation_deg: [0, 90, 0], color: [0.7, 0.7, 0.72]}
  - {mesh: ../../../../scenes/kitchen/meshes/fridge.obj, align: floor_centre, position: [-1.74, 0, 0.66], rotation_deg: [0, 90, 0], color: [0.85, 0.3, 0.25]}

  # east arm, against x = 2.1, facing west: a unit with a worktop, then a tall larder
  - {mesh: ../../rooms/meshes/box.obj, position: [1.8, 0, -1.1], scale: [0.6, 0.87, 1.2], color: [0.52, 0.62, 0.5]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.79, 0.87, -1.1], scale: [0.64, 0.04, 1.2], texture: ../../rooms/textures/planks.png, color: [0.78, 0.58, 0.38]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.8, 0, -0.2], scale: [0.6, 2.2, 0.6], color: [0.45, 0.54, 0.43]}

  # the butcher's trolley, free in the U and turned 15°: a top on four legs and a low shelf
  - {mesh: ../../rooms/meshes/box.obj, position: [0.1, 0.84, -0.62], rotation_deg: [0, 15, 0], scale: [0.7, 0.06, 0.5], texture: ../../rooms/textures/planks.png, color: [0.7, 0.5, 0.32]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.17, 0, -0.46], rotation_deg: [0, 15, 0], scale: [0.05, 0.84, 0.05], color: [0.25, 0.25, 0.27]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.45, 0, -0.62], rotation_deg: [0, 15, 0], scale: [0.05, 0.84, 0.05], color: [0.25, 0.25, 0.27]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.25, 0, -0.62], rotation_deg: [0, 15, 0], scale: [0.05, 0.84, 0.05], color: [0.25, 0.25, 0.27]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.37, 0, -0.78], rotation_deg: [0, 15, 0], scale: [0.05, 0.84, 0.05], color: [0.25, 0.25, 0.27]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.1, 0.2, -0.62], rotation_deg: [0, 15, 0], scale: [0.64, 0.03, 0.44], color: [0.7, 0.5, 0.32]}

  # the south half: a bench on the south wall, a table on four legs, two chairs, a bin
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.4, 0, 2.08], scale: [1.6, 0.45, 0.44], color: [0.3, 0.36, 0.52]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.4, 0.45, 2.24], scale: [1.6, 0.45, 0.1], color: [0.3, 0.36, 0.52]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.4, 0.72, 1.38], scale: [1.1, 0.04, 0.7], texture: ../../rooms/textures/planks.png, color: [0.9, 0.86, 0.78]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.9, 0, 1.08], scale: [0.05, 0.72, 0.05], color: [0.15, 0.15, 0.15]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.1, 0, 1.08], scale: [0.05, 0.72, 0.05], color: [0.15, 0.15, 0.15]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.9, 0, 1.68], scale: [0.05, 0.72, 0.05], color: [0.15, 0.15, 0.15]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.1, 0, 1.68], scale: [0.05, 0.72, 0.05], color: [0.15, 0.15, 0.15]}
  - {mesh: ../../../../scenes/kitchen/meshes/chair.obj, align: floor_centre, position: [-0.75, 0, 0.78], rotation_deg: [0, 180, 0], color: [0.85, 0.3, 0.25]}
  - {mesh: ../../../../scenes/kitchen/meshes/chair.obj, align: floor_centre, position: [0.0, 0, 0.74], rotation_deg: [0, 200, 0], color: [0.85, 0.3, 0.25]}
  - {mesh: ../../../../scenes/kitchen/meshes/trash_bin.obj, align: floor_centre, position: [1.85, 0, 0.42], color: [0.2, 0.3, 0.25]}

  # lamps and pictures
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-0.4, 1.85, 1.38], scale: [0.3, 0.25, 0.3], collide: false, color: [0.95, 0.7, 0.2]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [0.0, 2.45, -0.8], scale: [0.5, 0.08, 0.5], collide: false, color: [0.98, 0.98, 0.95]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [-0.4, 1.25, 2.29], rotation_deg: [0, 180, 0], scale: [0.8, 0.55, 1], collide: false, texture: ../../rooms/textures/stripes.png, color: [0.9, 0.55, 0.3]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [-2.09, 1.3, 1.6], rotation_deg: [0, 90, 0], scale: [0.45, 0.6, 1], collide: false, texture: ../../rooms/textures/checker.png, color: [0.3, 0.5, 0.75]}
