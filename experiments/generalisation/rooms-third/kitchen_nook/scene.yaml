# kitchen_nook: an L-shaped kitchen of 5.6 x 4.8 m, ceiling 2.6 m, written by hand (sealed test
# room: experiments/generalisation/rooms-third/README.md). A stair core fills the south-east corner
# (2.0 x 1.8 m, a door in its side), so the floor is an L: putty units run the whole north wall and
# down the east wall to a tall fridge and oven housing; the south-west arm is a breakfast nook with
# an L-shaped banquette (0.45 m), a table on a pedestal turned 12° and two chairs turned out. A
# low open shelf (1.0 m) half closes the nook and leaves a passage of 0.7 m to the stair core; a
# step stool turned 30° and a pair of recycling boxes turned 15° stand free.
# x: -2.8 (west) .. 2.8 (east), z: -2.4 (north) .. 2.4 (south).
name: kitchen_nook
category: kitchen
floor_height: 0.0
start: [0.2, -0.6]
bounds: [-2.8, -2.4, 2.8, 2.4]
light: {direction: [-0.4, -1.0, 0.3], ambient: 0.4}
cull_back_faces: false
objects:
  # shell: oak parquet, a white-blue tiled north wall, pistachio paint east, mustard striped paper west and south
  - {mesh: floor.obj, collide: false, texture: ../../rooms/textures/parquet.png, color: [0.66, 0.5, 0.36]}
  - {mesh: floor.obj, position: [0, 2.6, 0], rotation_deg: [180, 0, 0], collide: false, color: [0.97, 0.97, 0.96]}
  - {mesh: wall_w.obj, position: [0, 0, -2.4], texture: ../../rooms/textures/tiles.png, color: [0.86, 0.9, 0.95]}
  - {mesh: wall_w.obj, position: [0, 0, 2.4], rotation_deg: [0, 180, 0], texture: ../../rooms/textures/stripes.png, color: [0.86, 0.71, 0.36]}
  - {mesh: wall_d.obj, position: [-2.8, 0, 0], rotation_deg: [0, 90, 0], texture: ../../rooms/textures/stripes.png, color: [0.84, 0.69, 0.34]}
  - {mesh: wall_d.obj, position: [2.8, 0, 0], rotation_deg: [0, 270, 0], color: [0.78, 0.84, 0.66]}
  - {mesh: ../../../../scenes/kitchen/meshes/window_1.obj, position: [-0.19, 0, -2.34], collide: false}
  - {mesh: ../../../../scenes/bedroom/meshes/window_2.obj, position: [-2.74, 0, 1.5], rotation_deg: [0, 90, 0], collide: false}

  # the stair core in the south-east corner, with a door in its west side and a calendar on its north side
  - {mesh: ../../rooms/meshes/box.obj, position: [1.8, 0, 1.5], scale: [2.0, 2.6, 1.8], color: [0.9, 0.88, 0.84]}
  - {mesh: ../../../../scenes/kitchen/meshes/door.obj, position: [0.77, 0, 1.5], rotation_deg: [0, 270, 0], collide: false, color: [0.45, 0.5, 0.58]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [1.3, 1.2, 0.59], rotation_deg: [0, 180, 0], scale: [0.35, 0.5, 1], collide: false, texture: ../../rooms/textures/checker.png, color: [0.9, 0.4, 0.35]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [2.2, 1.3, 0.59], rotation_deg: [0, 180, 0], scale: [0.6, 0.45, 1], collide: false, texture: ../../rooms/textures/parquet.png, color: [0.4, 0.55, 0.7]}

  # the north run: units, stove and hood, units, the sink under the window, dishwasher, units to the corner
  - {mesh: ../../rooms/meshes/box.obj, position: [-2.35, 0, -2.09], scale: [0.9, 0.88, 0.62], color: [0.72, 0.68, 0.6]}
  - {mesh: ../../../../scenes/kitchen/meshes/stove.obj, align: floor_centre, position: [-1.6, 0, -2.09]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.95, 0, -2.09], scale: [0.7, 0.88, 0.62], color: [0.72, 0.68, 0.6]}
  - {mesh: ../../../../scenes/kitchen/meshes/sink_unit.obj, align: floor_centre, position: [-0.19, 0, -2.09], color: [0.72, 0.68, 0.6]}
  - {mesh: ../../../../scenes/kitchen/meshes/dishwasher.obj, align: floor_centre, position: [0.52, 0, -2.09], color: [0.75, 0.76, 0.78]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.81, 0, -2.09], scale: [1.98, 0.88, 0.62], color: [0.72, 0.68, 0.6]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-2.35, 0.88, -2.08], scale: [0.9, 0.04, 0.65], color: [0.14, 0.14, 0.15]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.95, 0.88, -2.08], scale: [0.7, 0.04, 0.65], color: [0.14, 0.14, 0.15]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.51, 0.88, -2.08], scale: [2.58, 0.04, 0.65], color: [0.14, 0.14, 0.15]}
  - {mesh: ../../../../scenes/kitchen/meshes/range_hood.obj, align: floor_centre, position: [-1.6, 1.6, -2.2], color: [0.72, 0.72, 0.74]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-2.35, 1.45, -2.22], scale: [0.9, 0.7, 0.36], color: [0.72, 0.68, 0.6]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.7, 1.45, -2.22], scale: [2.2, 0.7, 0.36], color: [0.72, 0.68, 0.6]}

  # the east run: units, the fridge and a tall oven housing against the stair core
  - {mesh: ../../rooms/meshes/box.obj, position: [2.49, 0, -1.19], scale: [0.62, 0.88, 1.18], color: [0.72, 0.68, 0.6]}
  - {mesh: ../../rooms/meshes/box.obj, position: [2.48, 0.88, -1.19], scale: [0.65, 0.04, 1.18], color: [0.14, 0.14, 0.15]}
  - {mesh: ../../../../scenes/kitchen/meshes/fridge.obj, align: floor_centre, position: [2.45, 0, -0.26], rotation_deg: [0, 270, 0], color: [0.82, 0.83, 0.85]}
  - {mesh: ../../rooms/meshes/box.obj, position: [2.49, 0, 0.34], scale: [0.62, 2.1, 0.52], color: [0.72, 0.68, 0.6]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [2.175, 0.95, 0.34], rotation_deg: [0, 270, 0], scale: [0.45, 0.45, 1], collide: false, color: [0.12, 0.12, 0.13]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [2.45, 0.92, -1.5], scale: [0.18, 0.3, 0.18], collide: false, color: [0.85, 0.2, 0.2]}

  # standing free: a step stool turned 30°, two recycling boxes turned 15°
  - {mesh: ../../rooms/meshes/box.obj, position: [1.35, 0, -1.15], rotation_deg: [0, 30, 0], scale: [0.42, 0.26, 0.34], color: [0.25, 0.55, 0.6]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.35, 0, 0.3], rotation_deg: [0, 15, 0], scale: [0.4, 0.36, 0.32], color: [0.2, 0.45, 0.25]}
  - {mesh: ../../rooms/meshes/box.obj, position: [1.76, 0, 0.19], rotation_deg: [0, 15, 0], scale: [0.4, 0.36, 0.32], color: [0.26, 0.36, 0.72]}

  # the low open shelf between kitchen and nook (0.7 m from the stair core), with books and a plant
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.6, 0, 0.62], scale: [1.4, 0.04, 0.35], color: [0.36, 0.26, 0.18]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.6, 0.48, 0.62], scale: [1.4, 0.03, 0.35], color: [0.36, 0.26, 0.18]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.6, 0.97, 0.62], scale: [1.44, 0.03, 0.37], color: [0.36, 0.26, 0.18]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.285, 0, 0.62], scale: [0.03, 1.0, 0.35], color: [0.36, 0.26, 0.18]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.6, 0, 0.62], scale: [0.03, 1.0, 0.35], color: [0.36, 0.26, 0.18]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.085, 0, 0.62], scale: [0.03, 1.0, 0.35], color: [0.36, 0.26, 0.18]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.95, 0.51, 0.62], scale: [0.6, 0.28, 0.26], texture: ../../rooms/textures/stripes.png, color: [0.6, 0.3, 0.45]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.25, 0.04, 0.62], scale: [0.5, 0.3, 0.26], texture: ../../rooms/textures/stripes.png, color: [0.3, 0.5, 0.7]}
  - {mesh: ../../../../scenes/living_room/meshes/plant_2.obj, align: floor_centre, position: [-0.25, 1.0, 0.62], scale: [0.5, 0.5, 0.5], collide: false}

  # the nook: an L-shaped banquette with backs and cushions, a pedestal table turned 12°, two chairs
  - {mesh: ../../rooms/meshes/box.obj, position: [-2.57, 0, 1.5], scale: [0.46, 0.45, 1.8], texture: ../../rooms/textures/planks.png, color: [0.92, 0.9, 0.85]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-2.74, 0.45, 1.5], scale: [0.12, 0.45, 1.8], texture: ../../rooms/textures/planks.png, color: [0.92, 0.9, 0.85]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.62, 0, 2.17], scale: [1.44, 0.45, 0.46], texture: ../../rooms/textures/planks.png, color: [0.92, 0.9, 0.85]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.62, 0.45, 2.34], scale: [1.44, 0.45, 0.12], texture: ../../rooms/textures/planks.png, color: [0.92, 0.9, 0.85]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-2.55, 0.45, 1.4], scale: [0.4, 0.08, 1.5], texture: ../../rooms/textures/carpet.png, color: [0.28, 0.52, 0.47]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.55, 0.45, 2.15], scale: [1.2, 0.08, 0.4], texture: ../../rooms/textures/carpet.png, color: [0.28, 0.52, 0.47]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.65, 0.72, 1.35], rotation_deg: [0, 12, 0], scale: [1.1, 0.04, 0.75], texture: ../../rooms/textures/planks.png, color: [0.93, 0.93, 0.9]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-1.65, 0, 1.35], scale: [0.12, 0.72, 0.12], color: [0.2, 0.2, 0.22]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-1.65, 0, 1.35], scale: [0.5, 0.04, 0.5], color: [0.2, 0.2, 0.22]}
  - {mesh: ../../../../scenes/kitchen/meshes/chair.obj, align: floor_centre, position: [-0.78, 0, 1.12], rotation_deg: [0, 282, 0], color: [0.85, 0.45, 0.2]}
  - {mesh: ../../../../scenes/kitchen/meshes/chair.obj, align: floor_centre, position: [-0.72, 0, 1.78], rotation_deg: [0, 305, 0], color: [0.85, 0.45, 0.2]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-1.65, 1.7, 1.35], scale: [0.4, 0.25, 0.4], collide: false, color: [0.85, 0.45, 0.2]}
  - {mesh: ../../../../scenes/kitchen/meshes/painting_3.obj, position: [-1.62, 0.1, 2.39], rotation_deg: [0, 180, 0], collide: false}

  # ceiling lights
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-0.6, 2.55, -1.0], scale: [0.3, 0.05, 0.3], collide: false, color: [0.99, 0.99, 0.96]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [1.0, 2.55, -1.0], scale: [0.3, 0.05, 0.3], collide: false, color: [0.99, 0.99, 0.96]}
