# kitchen_island: a kitchen of 6.6 x 5.2 m, ceiling 2.8 m, written by hand (sealed test room:
# experiments/generalisation/rooms/README.md). An L of counters along the north and west walls,
# a navy island with three stools in the middle (aisles of about 1.1 m around it), a dining table
# for four in the south-east corner. x: -3.3 (west) .. 3.3 (east), z: -2.6 (north) .. 2.6 (south).
name: kitchen_island
category: kitchen
floor_height: 0.0
start: [1.4, 0.2]
bounds: [-3.3, -2.6, 3.3, 2.6]
light: {direction: [-0.3, -1.0, 0.2], ambient: 0.38}
cull_back_faces: false
objects:
  # shell: honey parquet, a terracotta north wall, sage green walls
  - {mesh: floor.obj, collide: false, texture: ../textures/parquet.png, color: [0.92, 0.74, 0.5]}
  - {mesh: floor.obj, position: [0, 2.8, 0], rotation_deg: [180, 0, 0], collide: false, color: [0.97, 0.96, 0.93]}
  - {mesh: wall_w.obj, position: [0, 0, -2.6], color: [0.78, 0.45, 0.32]}
  - {mesh: wall_w.obj, position: [0, 0, 2.6], rotation_deg: [0, 180, 0], color: [0.62, 0.7, 0.55]}
  - {mesh: wall_d.obj, position: [-3.3, 0, 0], rotation_deg: [0, 90, 0], color: [0.6, 0.68, 0.53]}
  - {mesh: wall_d.obj, position: [3.3, 0, 0], rotation_deg: [0, 270, 0], color: [0.64, 0.72, 0.57]}
  - {mesh: ../../../../scenes/kitchen/meshes/window_2.obj, position: [-0.5, 0, 2.54], rotation_deg: [0, 180, 0], collide: false}
  - {mesh: ../../../../scenes/kitchen/meshes/window_2.obj, position: [0.9, 0, 2.54], rotation_deg: [0, 180, 0], collide: false}
  - {mesh: ../../../../scenes/bedroom/meshes/door.obj, position: [3.26, 0, -0.6], rotation_deg: [0, 270, 0], collide: false}

  # north run, against z = -2.6, facing south: cream base units, sink, dishwasher, fridge, pantry
  - {mesh: ../meshes/box.obj, position: [-3.0, 0, -2.3], scale: [0.6, 0.87, 0.6], color: [0.92, 0.9, 0.84]}
  - {mesh: ../meshes/box.obj, position: [-2.1, 0, -2.3], scale: [1.2, 0.87, 0.6], color: [0.92, 0.9, 0.84]}
  - {mesh: ../../../../scenes/kitchen/meshes/sink_unit.obj, align: floor_centre, position: [-1.09, 0, -2.29]}
  - {mesh: ../../../../scenes/kitchen/meshes/dishwasher.obj, align: floor_centre, position: [-0.38, 0, -2.29]}
  - {mesh: ../meshes/box.obj, position: [0.46, 0, -2.3], scale: [1.08, 0.87, 0.6], color: [0.92, 0.9, 0.84]}
  - {mesh: ../../../../scenes/kitchen/meshes/fridge.obj, align: floor_centre, position: [1.35, 0, -2.24]}
  - {mesh: ../meshes/box.obj, position: [2.3, 0, -2.3], scale: [1.2, 2.3, 0.6], color: [0.35, 0.22, 0.15]}
  - {mesh: ../meshes/box.obj, position: [-2.4, 0.87, -2.29], scale: [1.8, 0.04, 0.64], color: [0.18, 0.18, 0.2]}
  - {mesh: ../meshes/box.obj, position: [0.46, 0.87, -2.29], scale: [1.08, 0.04, 0.64], color: [0.18, 0.18, 0.2]}
  - {mesh: ../meshes/box.obj, position: [-1.9, 1.5, -2.42], scale: [2.2, 0.72, 0.36], color: [0.92, 0.9, 0.84]}
  - {mesh: ../meshes/box.obj, position: [0.2, 1.5, -2.42], scale: [1.4, 0.72, 0.36], color: [0.92, 0.9, 0.84]}

  # west run, against x = -3.3, facing east: base units either side of the stove
  - {mesh: ../meshes/box.obj, position: [-3.0, 0, -1.45], scale: [0.6, 0.87, 1.1], color: [0.92, 0.9, 0.84]}
  - {mesh: ../../../../scenes/kitchen/meshes/stove.obj, align: floor_centre, position: [-2.99, 0, -0.6], rotation_deg: [0, 90, 0]}
  - {mesh: ../meshes/box.obj, position: [-3.0, 0, 0.3], scale: [0.6, 0.87, 1.2], color: [0.92, 0.9, 0.84]}
  - {mesh: ../meshes/box.obj, position: [-2.99, 0.87, -1.45], scale: [0.64, 0.04, 1.1], color: [0.18, 0.18, 0.2]}
  - {mesh: ../meshes/box.obj, position: [-2.99, 0.87, 0.3], scale: [0.64, 0.04, 1.2], color: [0.18, 0.18, 0.2]}
  - {mesh: ../../../../scenes/kitchen/meshes/range_hood.obj, align: floor_centre, position: [-3.05, 1.6, -0.6], rotation_deg: [0, 90, 0]}
  - {mesh: ../meshes/box.obj, position: [-3.07, 0, 1.75], scale: [0.45, 1.1, 1.2], color: [0.85, 0.64, 0.2]}
  - {mesh: ../../../../scenes/living_room/meshes/plant_2.obj, align: floor_centre, position: [-3.0, 0, 2.3]}

  # the island and its stools
  - {mesh: ../meshes/box.obj, position: [-0.5, 0, -0.5], scale: [2.2, 0.87, 0.9], color: [0.15, 0.2, 0.38]}
  - {mesh: ../meshes/box.obj, position: [-0.5, 0.87, -0.5], scale: [2.32, 0.05, 1.02], color: [0.93, 0.93, 0.9]}
  - {mesh: ../../../../scenes/kitchen/meshes/stool.obj, align: floor_centre, position: [-1.2, 0, 0.22]}
  - {mesh: ../../../../scenes/kitchen/meshes/stool.obj, align: floor_centre, position: [-0.5, 0, 0.22]}
  - {mesh: ../../../../scenes/kitchen/meshes/stool.obj, align: floor_centre, position: [0.2, 0, 0.22]}

  # dining corner
  - {mesh: ../../../../scenes/kitchen/meshes/dining_table.obj, align: floor_centre, position: [2.1, 0, 1.65]}
  - {mesh: ../../../../scenes/kitchen/meshes/chair.obj, align: floor_centre, position: [1.75, 0, 0.98]}
  - {mesh: ../../../../scenes/kitchen/meshes/chair.obj, align: floor_centre, position: [2.45, 0, 0.98]}
  - {mesh: ../../../../scenes/kitchen/meshes/chair.obj, align: floor_centre, position: [1.75, 0, 2.3], rotation_deg: [0, 180, 0]}
  - {mesh: ../../../../scenes/kitchen/meshes/chair.obj, align: floor_centre, position: [2.45, 0, 2.3], rotation_deg: [0, 180, 0]}
  - {mesh: ../../../../scenes/kitchen/meshes/trash_bin.obj, align: floor_centre, position: [3.05, 0, -2.3]}

  # lamps and pictures
  - {mesh: ../meshes/cylinder.obj, position: [-1.1, 2.1, -0.5], scale: [0.36, 0.2, 0.36], collide: false, color: [0.1, 0.1, 0.1]}
  - {mesh: ../meshes/cylinder.obj, position: [0.1, 2.1, -0.5], scale: [0.36, 0.2, 0.36], collide: false, color: [0.1, 0.1, 0.1]}
  - {mesh: ../meshes/cylinder.obj, position: [2.1, 2.0, 1.65], scale: [0.5, 0.15, 0.5], collide: false, color: [0.95, 0.85, 0.5]}
  - {mesh: ../meshes/plane.obj, position: [3.29, 1.2, 1.6], rotation_deg: [0, 270, 0], scale: [1.0, 0.7, 1], collide: false, texture: ../textures/stripes.png, color: [0.25, 0.35, 0.7]}
  - {mesh: ../meshes/plane.obj, position: [-3.29, 1.35, 1.75], rotation_deg: [0, 90, 0], scale: [0.5, 0.6, 1], collide: false, texture: ../textures/checker.png, color: [0.9, 0.4, 0.3]}
