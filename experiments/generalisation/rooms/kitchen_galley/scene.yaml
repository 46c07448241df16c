# kitchen_galley: a galley kitchen of 3.0 x 6.4 m, ceiling 2.5 m, written by hand (sealed test
# room: experiments/generalisation/rooms/README.md). Two counter runs face each other across a
# corridor of 1.8 m; a fridge and a tall pantry at the window end, a small round table by the door.
# The format is docs/scenes.md. x: -1.5 (west) .. 1.5 (east), z: -3.2 (north) .. 3.2 (south).
name: kitchen_galley
category: kitchen
floor_height: 0.0
start: [0.0, 0.8]
bounds: [-1.5, -3.2, 1.5, 3.2]
light: {direction: [0.25, -1.0, 0.35], ambient: 0.42}
cull_back_faces: false
objects:
  # shell: checkered floor, cream walls, a mint-tiled window wall
  - {mesh: floor.obj, collide: false, texture: ../textures/checker.png}
  - {mesh: floor.obj, position: [0, 2.5, 0], rotation_deg: [180, 0, 0], collide: false, color: [0.95, 0.95, 0.9]}
  - {mesh: wall_w.obj, position: [0, 0, -3.2], texture: ../textures/tiles.png, color: [0.74, 0.92, 0.84]}
  - {mesh: wall_w.obj, position: [0, 0, 3.2], rotation_deg: [0, 180, 0], color: [0.93, 0.86, 0.62]}
  - {mesh: wall_d.obj, position: [-1.5, 0, 0], rotation_deg: [0, 90, 0], color: [0.93, 0.86, 0.62]}
  - {mesh: wall_d.obj, position: [1.5, 0, 0], rotation_deg: [0, 270, 0], color: [0.9, 0.82, 0.58]}
  - {mesh: ../../../../scenes/kitchen/meshes/window_1.obj, position: [0, 0, -3.14], collide: false}
  - {mesh: ../../../../scenes/kitchen/meshes/door.obj, position: [0.55, 0, 3.16], rotation_deg: [0, 180, 0], collide: false}

  # west run, against x = -1.5, facing east: green base units, a stove and a sink unit between them
  - {mesh: ../meshes/box.obj, position: [-1.2, 0, -2.82], scale: [0.58, 0.87, 0.76], color: [0.16, 0.33, 0.25]}
  - {mesh: ../../../../scenes/kitchen/meshes/stove.obj, align: floor_centre, position: [-1.19, 0, -2.14], rotation_deg: [0, 90, 0]}
  - {mesh: ../meshes/box.obj, position: [-1.2, 0, -1.55], scale: [0.58, 0.87, 0.58], color: [0.16, 0.33, 0.25]}
  - {mesh: ../../../../scenes/kitchen/meshes/sink_unit.obj, align: floor_centre, position: [-1.19, 0, -0.85], rotation_deg: [0, 90, 0]}
  - {mesh: ../meshes/box.obj, position: [-1.2, 0, 0.48], scale: [0.58, 0.87, 1.84], color: [0.16, 0.33, 0.25]}
  - {mesh: ../meshes/box.obj, position: [-1.19, 0.87, -2.82], scale: [0.62, 0.04, 0.76], texture: ../textures/planks.png, color: [0.86, 0.68, 0.46]}
  - {mesh: ../meshes/box.obj, position: [-1.19, 0.87, -1.55], scale: [0.62, 0.04, 0.58], texture: ../textures/planks.png, color: [0.86, 0.68, 0.46]}
  - {mesh: ../meshes/box.obj, position: [-1.19, 0.87, 0.48], scale: [0.62, 0.04, 1.84], texture: ../textures/planks.png, color: [0.86, 0.68, 0.46]}
  - {mesh: ../meshes/plane.obj, position: [-1.49, 0.91, -0.9], rotation_deg: [0, 90, 0], scale: [4.6, 0.55, 1], collide: false, color: [0.2, 0.46, 0.62]}
  - {mesh: ../../../../scenes/kitchen/meshes/range_hood.obj, align: floor_centre, position: [-1.25, 1.55, -2.14], rotation_deg: [0, 90, 0]}
  - {mesh: ../meshes/box.obj, position: [-1.33, 1.55, -1.2], scale: [0.34, 0.7, 1.3], color: [0.9, 0.9, 0.86]}
  - {mesh: ../meshes/box.obj, position: [-1.33, 1.55, 0.6], scale: [0.34, 0.7, 1.6], color: [0.9, 0.9, 0.86]}

  # east run, against x = 1.5, facing west: fridge and pantry at the window end, then base units
  - {mesh: ../../../../scenes/kitchen/meshes/fridge.obj, align: floor_centre, position: [1.14, 0, -2.84], rotation_deg: [0, 270, 0]}
  - {mesh: ../meshes/box.obj, position: [1.19, 0, -2.17], scale: [0.6, 2.2, 0.6], color: [0.12, 0.3, 0.36]}
  - {mesh: ../meshes/box.obj, position: [1.2, 0, -1.0], scale: [0.58, 0.87, 1.74], color: [0.16, 0.33, 0.25]}
  - {mesh: ../meshes/box.obj, position: [1.19, 0.87, -1.0], scale: [0.62, 0.04, 1.74], texture: ../textures/planks.png, color: [0.86, 0.68, 0.46]}
  - {mesh: ../../../../scenes/kitchen/meshes/shelf.obj, position: [1.39, 0, -1.0], rotation_deg: [0, 270, 0]}
  - {mesh: ../../../../scenes/kitchen/meshes/trash_bin.obj, align: floor_centre, position: [1.28, 0, 0.0]}
  - {mesh: ../meshes/box.obj, position: [1.32, 0, 1.3], scale: [0.34, 1.8, 1.0], color: [0.92, 0.92, 0.9]}
  - {mesh: ../../../../scenes/kitchen/meshes/plant.obj, align: floor_centre, position: [1.2, 0, 2.85]}

  # by the door: a round table for two
  - {mesh: ../meshes/cylinder.obj, position: [-0.95, 0, 2.45], scale: [0.7, 0.74, 0.7], color: [0.95, 0.95, 0.95]}
  - {mesh: ../../../../scenes/kitchen/meshes/stool.obj, align: floor_centre, position: [-0.95, 0, 1.8]}
  - {mesh: ../../../../scenes/kitchen/meshes/stool.obj, align: floor_centre, position: [-0.25, 0, 2.55]}

  # pendant lamps and a picture by the door
  - {mesh: ../meshes/cylinder.obj, position: [0, 2.0, -1.8], scale: [0.32, 0.22, 0.32], collide: false, color: [0.95, 0.55, 0.15]}
  - {mesh: ../meshes/cylinder.obj, position: [0, 2.0, 0.6], scale: [0.32, 0.22, 0.32], collide: false, color: [0.95, 0.55, 0.15]}
  - {mesh: ../meshes/plane.obj, position: [-1.49, 1.25, 2.4], rotation_deg: [0, 90, 0], scale: [0.6, 0.8, 1], collide: false, texture: ../textures/stripes.png, color: [0.85, 0.3, 0.35]}
