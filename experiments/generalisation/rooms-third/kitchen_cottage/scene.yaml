# kitchen_cottage: a cottage kitchen of 4.8 x 4.2 m, ceiling 2.4 m with oak beams, written by hand
# (sealed test room: experiments/generalisation/rooms-third/README.md). Navy units with oak tops
# run along the north wall with the sink under the window; a chimney breast juts out of the east
# wall and holds a cream range cooker in its recess, a tall mint fridge in the corner beside it. A
# scrubbed pine table on legs stands free, turned 8°, with four chairs, one pulled out and turned;
# a painted dresser on the west wall, a low boot bench by the door, a rocking chair turned 140° in
# the south-west corner and a log basket by the hearth.
# x: -2.4 (west) .. 2.4 (east), z: -2.1 (north) .. 2.1 (south).
name: kitchen_cottage
category: kitchen
floor_height: 0.0
start: [1.1, 1.25]
bounds: [-2.4, -2.1, 2.4, 2.1]
light: {direction: [0.35, -1.0, -0.25], ambient: 0.4}
cull_back_faces: false
objects:
  # shell: terracotta floor tiles, butter yellow walls, pale blue ticking on the west wall, limewash east
  - {mesh: floor.obj, collide: false, texture: ../../rooms/textures/tiles.png, color: [0.74, 0.44, 0.32]}
  - {mesh: floor.obj, position: [0, 2.4, 0], rotation_deg: [180, 0, 0], collide: false, color: [0.96, 0.94, 0.88]}
  - {mesh: wall_w.obj, position: [0, 0, -2.1], color: [0.94, 0.86, 0.58]}
  - {mesh: wall_w.obj, position: [0, 0, 2.1], rotation_deg: [0, 180, 0], color: [0.93, 0.85, 0.57]}
  - {mesh: wall_d.obj, position: [-2.4, 0, 0], rotation_deg: [0, 90, 0], texture: ../../rooms/textures/stripes.png, color: [0.84, 0.88, 0.93]}
  - {mesh: wall_d.obj, position: [2.4, 0, 0], rotation_deg: [0, 270, 0], color: [0.9, 0.87, 0.8]}
  - {mesh: ../../../../scenes/kitchen/meshes/window_1.obj, position: [-0.6, 0, -2.04], collide: false}
  - {mesh: ../../../../scenes/kitchen/meshes/window_2.obj, position: [-2.34, 0, -1.2], rotation_deg: [0, 90, 0], collide: false}
  - {mesh: ../../../../scenes/kitchen/meshes/door.obj, position: [1.2, 0, 2.06], rotation_deg: [0, 180, 0], collide: false, color: [0.3, 0.38, 0.3]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0, 2.25, -1.2], scale: [4.8, 0.15, 0.14], collide: false, texture: ../../rooms/textures/planks.png, color: [0.48, 0.34, 0.22]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0, 2.25, 0.0], scale: [4.8, 0.15, 0.14], collide: false, texture: ../../rooms/textures/planks.png, color: [0.48, 0.34, 0.22]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0, 2.25, 1.2], scale: [4.8, 0.15, 0.14], collide: false, texture: ../../rooms/textures/planks.png, color: [0.48, 0.34, 0.22]}

  # the north run: navy units, the sink under the window, oak tops, open shelves with plates
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.7, 0, -1.8], scale: [1.4, 0.87, 0.6], color: [0.2, 0.26, 0.4]}
  - {mesh: ../../../../scenes/kitchen/meshes/sink_unit.obj, align: floor_centre, position: [-0.59, 0, -1.79], color: [0.2, 0.26, 0.4]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.31, 0, -1.8], scale: [0.98, 0.87, 0.6], color: [0.2, 0.26, 0.4]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.7, 0.87, -1.78], scale: [1.4, 0.04, 0.64], texture: ../../rooms/textures/planks.png, color: [0.78, 0.6, 0.38]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.31, 0.87, -1.78], scale: [0.98, 0.04, 0.64], texture: ../../rooms/textures/planks.png, color: [0.78, 0.6, 0.38]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.7, 1.45, -1.99], scale: [1.3, 0.03, 0.22], collide: false, texture: ../../rooms/textures/planks.png, color: [0.78, 0.6, 0.38]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.7, 1.8, -1.99], scale: [1.3, 0.03, 0.22], collide: false, texture: ../../rooms/textures/planks.png, color: [0.78, 0.6, 0.38]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-2.05, 1.6, -2.02], rotation_deg: [90, 0, 0], scale: [0.24, 0.02, 0.24], collide: false, color: [0.9, 0.92, 0.95]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-1.75, 1.6, -2.02], rotation_deg: [90, 0, 0], scale: [0.24, 0.02, 0.24], collide: false, color: [0.35, 0.5, 0.75]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-1.45, 1.6, -2.02], rotation_deg: [90, 0, 0], scale: [0.24, 0.02, 0.24], collide: false, color: [0.9, 0.92, 0.95]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [0.3, 0.91, -1.85], scale: [0.2, 0.22, 0.2], collide: false, color: [0.85, 0.5, 0.25]}
  - {mesh: ../../../../scenes/kitchen/meshes/trash_bin.obj, align: floor_centre, position: [1.15, 0, -1.86], color: [0.6, 0.62, 0.6]}

  # the chimney breast on the east wall: two piers, the chimney above, an oak mantel beam, soot at the back
  - {mesh: ../../rooms/meshes/box.obj, position: [2.15, 0, -0.625], scale: [0.5, 1.5, 0.25], color: [0.92, 0.9, 0.84]}
  - {mesh: ../../rooms/meshes/box.obj, position: [2.15, 0, 0.625], scale: [0.5, 1.5, 0.25], color: [0.92, 0.9, 0.84]}
  - {mesh: ../../rooms/meshes/box.obj, position: [2.15, 1.5, 0], scale: [0.5, 0.9, 1.5], color: [0.92, 0.9, 0.84]}
  - {mesh: ../../rooms/meshes/box.obj, position: [2.1, 1.4, 0], scale: [0.62, 0.14, 1.62], collide: false, texture: ../../rooms/textures/planks.png, color: [0.42, 0.3, 0.2]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [2.39, 0.9, 0], rotation_deg: [0, 270, 0], scale: [1.0, 0.5, 1], collide: false, color: [0.18, 0.16, 0.15]}

  # the range cooker in the recess: body, black hob, two oven doors; the mint fridge in the corner
  - {mesh: ../../rooms/meshes/box.obj, position: [2.08, 0, 0], scale: [0.62, 0.9, 0.98], color: [0.9, 0.86, 0.72]}
  - {mesh: ../../rooms/meshes/box.obj, position: [2.08, 0.9, 0], scale: [0.6, 0.03, 0.94], collide: false, color: [0.1, 0.1, 0.1]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [1.765, 0.25, -0.23], rotation_deg: [0, 270, 0], scale: [0.4, 0.45, 1], collide: false, color: [0.15, 0.15, 0.16]}
  - {mesh: ../../rooms/meshes/plane.obj, position: [1.765, 0.25, 0.23], rotation_deg: [0, 270, 0], scale: [0.4, 0.45, 1], collide: false, color: [0.15, 0.15, 0.16]}
  - {mesh: ../../../../scenes/kitchen/meshes/fridge.obj, align: floor_centre, position: [2.04, 0, -1.74], rotation_deg: [0, 180, 0], color: [0.7, 0.86, 0.78]}

  # the pine table on four legs, turned 8°, with four chairs (one pulled out and turned)
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.6, 0.72, 0.3], rotation_deg: [0, 8, 0], scale: [1.6, 0.05, 0.85], texture: ../../rooms/textures/planks.png, color: [0.85, 0.72, 0.52]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.18, 0, 0.56], rotation_deg: [0, 8, 0], scale: [0.07, 0.72, 0.07], color: [0.5, 0.36, 0.24]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.28, 0, 0.77], rotation_deg: [0, 8, 0], scale: [0.07, 0.72, 0.07], color: [0.5, 0.36, 0.24]}
  - {mesh: ../../rooms/meshes/box.obj, position: [0.08, 0, -0.17], rotation_deg: [0, 8, 0], scale: [0.07, 0.72, 0.07], color: [0.5, 0.36, 0.24]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-1.38, 0, 0.04], rotation_deg: [0, 8, 0], scale: [0.07, 0.72, 0.07], color: [0.5, 0.36, 0.24]}
  - {mesh: ../../../../scenes/kitchen/meshes/chair.obj, align: floor_centre, position: [-1.09, 0, -0.29], rotation_deg: [0, 8, 0], color: [0.66, 0.28, 0.22]}
  - {mesh: ../../../../scenes/kitchen/meshes/chair.obj, align: floor_centre, position: [-0.29, 0, -0.4], rotation_deg: [0, 8, 0], color: [0.66, 0.28, 0.22]}
  - {mesh: ../../../../scenes/kitchen/meshes/chair.obj, align: floor_centre, position: [-0.91, 0, 1.0], rotation_deg: [0, 188, 0], color: [0.66, 0.28, 0.22]}
  - {mesh: ../../../../scenes/kitchen/meshes/chair.obj, align: floor_centre, position: [-0.04, 0, 1.03], rotation_deg: [0, 215, 0], color: [0.66, 0.28, 0.22]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-0.95, 1.6, 0.35], scale: [0.3, 0.2, 0.3], collide: false, color: [0.2, 0.3, 0.28]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-0.25, 1.6, 0.25], scale: [0.3, 0.2, 0.3], collide: false, color: [0.2, 0.3, 0.28]}

  # the west wall: a painted dresser with plates on its rack
  - {mesh: ../../rooms/meshes/box.obj, position: [-2.15, 0, 0.4], scale: [0.5, 0.85, 1.4], color: [0.55, 0.68, 0.62]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-2.15, 0.85, 0.4], scale: [0.54, 0.04, 1.44], texture: ../../rooms/textures/planks.png, color: [0.78, 0.6, 0.38]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-2.27, 0.89, 0.4], scale: [0.26, 1.15, 1.36], color: [0.55, 0.68, 0.62]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-2.13, 1.45, 0.0], rotation_deg: [0, 0, 90], scale: [0.26, 0.02, 0.26], collide: false, color: [0.95, 0.95, 0.93]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-2.13, 1.45, 0.4], rotation_deg: [0, 0, 90], scale: [0.26, 0.02, 0.26], collide: false, color: [0.72, 0.3, 0.26]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-2.13, 1.45, 0.8], rotation_deg: [0, 0, 90], scale: [0.26, 0.02, 0.26], collide: false, color: [0.95, 0.95, 0.93]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-2.13, 1.78, 0.2], rotation_deg: [0, 0, 90], scale: [0.22, 0.02, 0.22], collide: false, color: [0.35, 0.5, 0.75]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [-2.13, 1.78, 0.6], rotation_deg: [0, 0, 90], scale: [0.22, 0.02, 0.22], collide: false, color: [0.35, 0.5, 0.75]}

  # by the door: a low boot bench with coats above it; a rocking chair turned 140°; a log basket
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.4, 0, 1.9], scale: [1.1, 0.45, 0.36], texture: ../../rooms/textures/planks.png, color: [0.55, 0.68, 0.62]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.4, 1.6, 2.08], scale: [1.0, 0.08, 0.03], collide: false, texture: ../../rooms/textures/planks.png, color: [0.48, 0.34, 0.22]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.7, 1.0, 2.0], scale: [0.4, 0.6, 0.12], collide: false, color: [0.25, 0.4, 0.3]}
  - {mesh: ../../rooms/meshes/box.obj, position: [-0.2, 1.05, 2.0], scale: [0.36, 0.55, 0.12], collide: false, color: [0.7, 0.55, 0.2]}
  - {mesh: ../../../../scenes/living_room/meshes/armchair.obj, align: floor_centre, position: [-1.72, 0, 1.55], rotation_deg: [0, 140, 0], color: [0.8, 0.62, 0.2]}
  - {mesh: ../../rooms/meshes/cylinder.obj, position: [1.95, 0, 1.15], scale: [0.42, 0.38, 0.42], texture: ../../rooms/textures/carpet.png, color: [0.6, 0.45, 0.28]}
  - {mesh: ../../../../scenes/bedroom/meshes/rug.obj, align: floor_centre, position: [1.2, 0, 0.0], rotation_deg: [0, 90, 0], scale: [0.55, 1, 0.7], collide: false, texture: ../../rooms/textures/carpet.png, color: [0.7, 0.35, 0.3]}
  - {mesh: ../../../../scenes/kitchen/meshes/plant.obj, align: floor_centre, position: [-1.2, 0.91, -1.95], scale: [0.6, 0.6, 0.6], collide: false}
  - {mesh: ../../../../scenes/kitchen/meshes/painting_2.obj, position: [0.3, 0, 2.08], rotation_deg: [0, 180, 0], collide: false}
